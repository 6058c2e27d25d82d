#include <pcl_symmetry/generation/circuit_image.h>

#include <pcl_symmetry/generation/random_stream.h>

#include "parameter_checks.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <map>
#include <utility>

namespace pcl_symmetry {

namespace {

using generation_detail::ParameterFailure;
using generation_detail::text;

constexpr std::uint32_t kMaxSide = 16384;

// ---------------------------------------------------------------------------------------------
// Distributions of our own (std:: distributions differ between standard libraries).

/** Uniform in [0, n), n >= 1, by rejection on the engine's 32-bit outputs. */
std::uint32_t
uniformBelow (std::mt19937& rng, std::uint32_t n)
{
  const std::uint64_t range = std::uint64_t (1) << 32;
  const std::uint64_t limit = range - range % n;
  for (;;) {
    const std::uint64_t x = rng ();
    if (x < limit)
      return static_cast<std::uint32_t> (x % n);
  }
}

/** Uniform in (0, 1). */
double
uniformOpen (std::mt19937& rng)
{
  return (static_cast<double> (rng ()) + 0.5) / 4294967296.0;
}

/** Fisher-Yates shuffle with uniformBelow. */
template <typename T>
void
shuffle (std::vector<T>& values, std::mt19937& rng)
{
  for (std::size_t i = values.size (); i > 1; --i)
    std::swap (values[i - 1], values[uniformBelow (rng, static_cast<std::uint32_t> (i))]);
}

/** Standard normal (Box-Muller, one value per call). */
double
standardNormal (std::mt19937& rng)
{
  const double a = uniformOpen (rng);
  const double b = uniformOpen (rng);
  return std::sqrt (-2.0 * std::log (a)) *
         std::cos (2.0 * generation_detail::kPi * b);
}

// ---------------------------------------------------------------------------------------------
// A tiny integer rasteriser for the symbol bitmaps.

/** A w x h binary bitmap, ink[y * w + x]. */
class Bitmap
{
public:
  Bitmap (int width, int height)
  : width_ (width), height_ (height), ink_ (static_cast<std::size_t> (width * height), 0)
  {}

  int
  width () const
  {
    return width_;
  }

  int
  height () const
  {
    return height_;
  }

  bool
  ink (int x, int y) const
  {
    return ink_[static_cast<std::size_t> (y * width_ + x)] != 0;
  }

  void
  plot (int x, int y)
  {
    if (x >= 0 && y >= 0 && x < width_ && y < height_)
      ink_[static_cast<std::size_t> (y * width_ + x)] = 1;
  }

  /** Bresenham line; \a thickness 2 plots a 2 x 2 brush (extending right and down). */
  void
  line (int x0, int y0, int x1, int y1, int thickness = 2)
  {
    const int dx = std::abs (x1 - x0), sx = x0 < x1 ? 1 : -1;
    const int dy = -std::abs (y1 - y0), sy = y0 < y1 ? 1 : -1;
    int error = dx + dy;
    for (;;) {
      brush (x0, y0, thickness);
      if (x0 == x1 && y0 == y1)
        break;
      const int e2 = 2 * error;
      if (e2 >= dy) {
        error += dy;
        x0 += sx;
      }
      if (e2 <= dx) {
        error += dx;
        y0 += sy;
      }
    }
  }

  /** The part of the ring of centre (cx2 / 2, cy2 / 2) and radius r2 / 2 (half-pixel units)
    * and width \a thickness px that lies above its centre (dy <= 0) when \a upper_half, all of
    * it otherwise. Pixel centres are at integer coordinates. */
  void
  ring (int cx2, int cy2, int r2, int thickness, bool upper_half)
  {
    const int inner = r2 - thickness, outer = r2 + thickness;
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const int dx = 2 * x - cx2, dy = 2 * y - cy2;
        const int d = dx * dx + dy * dy;
        if (d >= inner * inner && d <= outer * outer && (!upper_half || dy <= 0))
          plot (x, y);
      }
  }

  /** Fill the triangle (a, b, c) (pixel centres inside or on an edge). */
  void
  fillTriangle (int ax, int ay, int bx, int by, int cx, int cy)
  {
    auto edge = [] (int px, int py, int qx, int qy, int x, int y) {
      return (qx - px) * (y - py) - (qy - py) * (x - px);
    };
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const int e0 = edge (ax, ay, bx, by, x, y);
        const int e1 = edge (bx, by, cx, cy, x, y);
        const int e2 = edge (cx, cy, ax, ay, x, y);
        if ((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0))
          plot (x, y);
      }
  }

private:
  void
  brush (int x, int y, int thickness)
  {
    for (int j = 0; j < thickness; ++j)
      for (int i = 0; i < thickness; ++i)
        plot (x + i, y + j);
  }

  int width_, height_;
  std::vector<unsigned char> ink_;
};

/** A symbol: its bitmap and the ends of its leads (on the bitmap border). */
struct Symbol
{
  std::string name;
  Bitmap bitmap;
  std::vector<std::array<int, 2>> terminals;
};

Symbol
resistor ()
{
  Symbol s{"resistor", Bitmap (32, 12), {{0, 6}, {31, 6}}};
  Bitmap& b = s.bitmap;
  b.line (0, 6, 5, 6, 1);
  const int zig[][2] = {{6, 6}, {8, 1}, {12, 9}, {16, 1}, {20, 9}, {24, 1}, {26, 6}};
  for (int i = 0; i + 1 < 7; ++i)
    b.line (zig[i][0], zig[i][1], zig[i + 1][0], zig[i + 1][1]);
  b.line (27, 6, 31, 6, 1);
  return s;
}

Symbol
diode ()
{
  Symbol s{"diode", Bitmap (28, 16), {{0, 8}, {27, 8}}};
  Bitmap& b = s.bitmap;
  b.line (0, 8, 7, 8, 1);
  b.line (8, 2, 8, 13);
  b.line (8, 2, 18, 8);
  b.line (8, 13, 18, 8);
  b.line (19, 2, 19, 13);
  b.line (21, 8, 27, 8, 1);
  return s;
}

Symbol
opAmp ()
{
  Symbol s{"op_amp", Bitmap (32, 30), {{0, 8}, {0, 21}, {31, 14}}};
  Bitmap& b = s.bitmap;
  b.line (6, 2, 6, 26);
  b.line (6, 2, 26, 14);
  b.line (6, 26, 26, 14);
  b.line (0, 8, 5, 8, 1);   // inverting input
  b.line (0, 21, 5, 21, 1); // non-inverting input
  b.line (28, 14, 31, 14, 1);
  b.line (9, 8, 13, 8, 1);   // '-'
  b.line (9, 21, 13, 21, 1); // '+'
  b.line (11, 19, 11, 23, 1);
  return s;
}

Symbol
transistor ()
{
  Symbol s{"transistor", Bitmap (28, 28), {{0, 14}, {20, 0}, {20, 27}}};
  Bitmap& b = s.bitmap;
  b.ring (30, 28, 22, 1, false);  // circle of radius 11 around (15, 14)
  b.line (0, 14, 9, 14, 1);       // base lead
  b.line (10, 7, 10, 20);         // base bar
  b.line (12, 11, 20, 5, 1);      // collector
  b.line (20, 0, 20, 5, 1);
  b.line (12, 17, 20, 23, 1);     // emitter
  b.line (20, 23, 20, 27, 1);
  b.fillTriangle (20, 23, 14, 22, 17, 18); // the emitter's arrow
  return s;
}

Symbol
letterF ()
{
  Symbol s{"letter_f", Bitmap (16, 24), {}};
  Bitmap& b = s.bitmap;
  b.line (3, 2, 3, 20);
  b.line (3, 2, 12, 2);
  b.line (3, 10, 9, 10);
  return s;
}

Symbol
capacitor ()
{
  Symbol s{"capacitor", Bitmap (24, 20), {{0, 10}, {23, 10}}};
  Bitmap& b = s.bitmap;
  b.line (0, 10, 8, 10, 1);
  b.line (9, 2, 9, 17);
  b.line (13, 2, 13, 17);
  b.line (15, 10, 23, 10, 1);
  return s;
}

Symbol
inductor ()
{
  Symbol s{"inductor", Bitmap (32, 12), {{0, 9}, {31, 9}}};
  Bitmap& b = s.bitmap;
  b.line (0, 9, 3, 9, 1);
  for (int k = 0; k < 4; ++k)
    b.ring (2 * (7 + 6 * k) + 1, 18, 6, 1, true); // radius 3 around (7.5 + 6k, 9)
  b.line (28, 9, 31, 9, 1);
  return s;
}

Symbol
ground ()
{
  Symbol s{"ground", Bitmap (21, 20), {{10, 0}}};
  Bitmap& b = s.bitmap;
  b.line (10, 0, 10, 8, 1);
  b.line (2, 9, 17, 9);
  b.line (5, 13, 14, 13);
  b.line (8, 17, 11, 17);
  return s;
}

const std::vector<Symbol>&
allSymbols ()
{
  static const std::vector<Symbol> symbols = {resistor (), diode (),  opAmp (),    transistor (),
                                              letterF (),  capacitor (), inductor (), ground ()};
  return symbols;
}

/** Dark colours of the symbol types when CircuitImageParameters::coloured_symbols. */
pcl::RGB
inkColour (int symbol, bool coloured)
{
  static const unsigned char palette[][3] = {{120, 0, 0},  {0, 90, 0},   {0, 0, 120},
                                             {100, 60, 0}, {90, 0, 100}, {0, 80, 100},
                                             {60, 60, 60}, {110, 40, 40}};
  pcl::RGB colour;
  colour.r = colour.g = colour.b = 0;
  colour.a = 255;
  if (coloured) {
    const unsigned char* c = palette[symbol % 8];
    colour.r = c[0];
    colour.g = c[1];
    colour.b = c[2];
  }
  return colour;
}

pcl::RGB
white ()
{
  pcl::RGB colour;
  colour.r = colour.g = colour.b = colour.a = 255;
  return colour;
}

// ---------------------------------------------------------------------------------------------
// Wiring.

/** Where a terminal's stub meets a channel, and which channel segment that is. */
struct ChannelPoint
{
  int stamp = 0;
  std::int64_t u = 0, v = 0;
  /** true: on a vertical channel (column line \a line, between row lines segment and
    * segment + 1); false: on a horizontal channel. */
  bool vertical = false;
  std::int64_t line = 0, segment = 0;
  /** The end of the segment the wire must leave by (0: top or left, 1: bottom or right), when
    * another terminal of the same stamp reaches the same segment (the two inputs of an op-amp
    * would be shorted otherwise); -1: free. */
  int forced_end = -1;
};

class Canvas
{
public:
  Canvas (RgbImage& image, const pcl::RGB& ink) : image_ (image), ink_ (ink) {}

  void
  horizontal (std::int64_t u0, std::int64_t u1, std::int64_t v)
  {
    for (std::int64_t u = std::min (u0, u1); u <= std::max (u0, u1); ++u)
      image_.at (static_cast<int> (u), static_cast<int> (v)) = ink_;
  }

  void
  vertical (std::int64_t u, std::int64_t v0, std::int64_t v1)
  {
    for (std::int64_t v = std::min (v0, v1); v <= std::max (v0, v1); ++v)
      image_.at (static_cast<int> (u), static_cast<int> (v)) = ink_;
  }

private:
  RgbImage& image_;
  pcl::RGB ink_;
};

/** The channel grid: column lines at x0 + c * cell (c = 0..columns), row lines at
  * y0 + r * cell (r = 0..rows). */
struct Grid
{
  std::int64_t x0 = 0, y0 = 0, cell = 0, columns = 0, rows = 0;

  std::int64_t
  columnLine (std::int64_t c) const
  {
    return x0 + c * cell;
  }

  std::int64_t
  rowLine (std::int64_t r) const
  {
    return y0 + r * cell;
  }
};

/** Route a wire from \a p to \a q along the channels: each leaves its channel segment at its
  * forced end or else the end nearer the other point, then the wire runs along the row line
  * and the column line between the two junctions. */
void
route (const ChannelPoint& p, const ChannelPoint& q, const Grid& grid, Canvas& canvas)
{
  if (p.vertical == q.vertical && p.line == q.line && p.segment == q.segment &&
      p.forced_end < 0 && q.forced_end < 0) {
    if (p.vertical)
      canvas.vertical (p.u, p.v, q.v);
    else
      canvas.horizontal (p.u, q.u, p.v);
    return;
  }
  // Each end goes to the end of its channel segment nearer the other point.
  auto junction = [&] (const ChannelPoint& a, const ChannelPoint& b) {
    const std::int64_t first = a.vertical ? grid.rowLine (a.segment) : grid.columnLine (a.segment);
    const std::int64_t second =
        a.vertical ? grid.rowLine (a.segment + 1) : grid.columnLine (a.segment + 1);
    const std::int64_t along = a.vertical ? a.v : a.u, target = a.vertical ? b.v : b.u;
    const int end = a.forced_end >= 0                                       ? a.forced_end
                    : std::abs (target - first) <= std::abs (target - second) ? 0
                                                                              : 1;
    const std::int64_t stop = end == 0 ? first : second;
    if (a.vertical) {
      canvas.vertical (a.u, along, stop);
      return std::array<std::int64_t, 2>{a.u, stop};
    }
    canvas.horizontal (along, stop, a.v);
    return std::array<std::int64_t, 2>{stop, a.v};
  };
  const std::array<std::int64_t, 2> jp = junction (p, q);
  const std::array<std::int64_t, 2> jq = junction (q, p);
  canvas.horizontal (jp[0], jq[0], jp[1]);
  canvas.vertical (jq[0], jp[1], jq[1]);
}

} // namespace

std::array<std::uint32_t, 2>
CircuitStamp::toImage (std::uint32_t x, std::uint32_t y) const
{
  std::uint32_t w = symbolWidth (), h = symbolHeight ();
  if (mirrored)
    x = w - 1 - x;
  for (int k = 0; k < (quarter_turns % 4 + 4) % 4; ++k) {
    const std::uint32_t turned_x = y, turned_y = w - 1 - x;
    x = turned_x;
    y = turned_y;
    std::swap (w, h);
  }
  return {u0 + x, v0 + y};
}

const std::vector<std::string>&
circuitSymbolNames ()
{
  static const std::vector<std::string> names = [] {
    std::vector<std::string> result;
    for (const Symbol& symbol : allSymbols ())
      result.push_back (symbol.name);
    return result;
  }();
  return names;
}

CircuitImage
generateCircuitImage (const CircuitImageParameters& p)
{
  const ParameterFailure fail ("CircuitImageParameters");
  const std::vector<Symbol>& symbols = allSymbols ();
  if (p.width == 0 || p.width > kMaxSide)
    fail ("width", "must be in [1, " + text (kMaxSide) + "], got " + text (p.width));
  if (p.height == 0 || p.height > kMaxSide)
    fail ("height", "must be in [1, " + text (kMaxSide) + "], got " + text (p.height));
  if (p.symbol_types < 1 || p.symbol_types > static_cast<int> (symbols.size ()))
    fail ("symbol_types", "must be in [1, " + text (symbols.size ()) + "], got " +
                              text (p.symbol_types));
  if (p.stamps_per_type < 0)
    fail ("stamps_per_type", "must be >= 0, got " + text (p.stamps_per_type));
  if (p.margin == 0)
    fail ("margin", "must be >= 1, got 0");
  if (!std::isfinite (p.noise_sigma) || p.noise_sigma < 0.0)
    fail ("noise_sigma", "must be finite and >= 0, got " + text (p.noise_sigma));
  int longest = 0;
  for (int t = 0; t < p.symbol_types; ++t)
    longest = std::max ({longest, symbols[t].bitmap.width (), symbols[t].bitmap.height ()});
  const std::int64_t cell = p.cell_size;
  if (cell < longest + 2 * static_cast<std::int64_t> (p.margin) + 1)
    fail ("cell_size", "must be at least the longest symbol side (" + text (longest) +
                           ") + 2 * margin + 1 = " + text (longest + 2 * p.margin + 1) +
                           ", got " + text (p.cell_size));
  if (cell > kMaxSide)
    fail ("cell_size", "must be at most " + text (kMaxSide) + ", got " + text (p.cell_size));
  Grid grid;
  grid.cell = cell;
  grid.columns = (static_cast<std::int64_t> (p.width) - 2) / cell;
  grid.rows = (static_cast<std::int64_t> (p.height) - 2) / cell;
  if (grid.columns < 1)
    fail ("width", "must be at least cell_size + 2 = " + text (cell + 2) + ", got " +
                       text (p.width));
  if (grid.rows < 1)
    fail ("height", "must be at least cell_size + 2 = " + text (cell + 2) + ", got " +
                        text (p.height));
  grid.x0 = (p.width - grid.columns * cell) / 2;
  grid.y0 = (p.height - grid.rows * cell) / 2;
  const std::int64_t num_stamps = static_cast<std::int64_t> (p.symbol_types) * p.stamps_per_type;
  if (num_stamps > grid.columns * grid.rows)
    fail ("stamps_per_type",
          "cannot place " + text (num_stamps) + " stamps (" + text (p.symbol_types) + " types x " +
              text (p.stamps_per_type) + ") in the " + text (grid.columns * grid.rows) +
              " cells (" + text (grid.columns) + " x " + text (grid.rows) + " of " + text (cell) +
              " px) of a " + text (p.width) + " x " + text (p.height) + " image");

  CircuitImage result;
  result.image = RgbImage (p.width, p.height, white ());
  result.image.is_dense = true;
  result.stamp_of_pixel.assign (static_cast<std::size_t> (p.width) * p.height, 0);
  for (int t = 0; t < p.symbol_types; ++t) {
    const Bitmap& bitmap = symbols[t].bitmap;
    result.symbol_names.push_back (symbols[t].name);
    RgbImage picture (bitmap.width (), bitmap.height (), white ());
    for (int y = 0; y < bitmap.height (); ++y)
      for (int x = 0; x < bitmap.width (); ++x)
        if (bitmap.ink (x, y))
          picture.at (x, y) = inkColour (t, p.coloured_symbols);
    result.symbol_bitmaps.push_back (picture);
  }

  // Placement: distinct random cells, a random offset in the cell, transforms cycled per type.
  std::mt19937 placement = makeRandomStream (p.seed, 1);
  std::vector<std::int64_t> cells (static_cast<std::size_t> (grid.columns * grid.rows));
  for (std::size_t i = 0; i < cells.size (); ++i)
    cells[i] = static_cast<std::int64_t> (i);
  shuffle (cells, placement);
  std::vector<std::pair<int, bool>> transforms; // (quarter turns, mirrored)
  for (int mirrored = 0; mirrored < (p.mirrors ? 2 : 1); ++mirrored)
    for (int turns = 0; turns < (p.rotations ? 4 : 1); ++turns)
      transforms.emplace_back (turns, mirrored != 0);
  std::vector<std::int64_t> cell_of_stamp;
  for (int t = 0; t < p.symbol_types; ++t) {
    std::vector<std::pair<int, bool>> order = transforms;
    shuffle (order, placement);
    for (int k = 0; k < p.stamps_per_type; ++k) {
      CircuitStamp stamp;
      stamp.symbol = t;
      stamp.quarter_turns = order[static_cast<std::size_t> (k) % order.size ()].first;
      stamp.mirrored = order[static_cast<std::size_t> (k) % order.size ()].second;
      const std::uint32_t w = static_cast<std::uint32_t> (symbols[t].bitmap.width ());
      const std::uint32_t h = static_cast<std::uint32_t> (symbols[t].bitmap.height ());
      stamp.box_width = stamp.quarter_turns % 2 == 0 ? w : h;
      stamp.box_height = stamp.quarter_turns % 2 == 0 ? h : w;
      const std::int64_t c = cells[result.stamps.size ()];
      const std::int64_t left = grid.columnLine (c % grid.columns) + 1 + p.margin;
      const std::int64_t top = grid.rowLine (c / grid.columns) + 1 + p.margin;
      const std::int64_t slack = cell - 1 - 2 * static_cast<std::int64_t> (p.margin);
      stamp.u0 = static_cast<std::uint32_t> (
          left + uniformBelow (placement, static_cast<std::uint32_t> (slack - stamp.box_width + 1)));
      stamp.v0 = static_cast<std::uint32_t> (
          top + uniformBelow (placement, static_cast<std::uint32_t> (slack - stamp.box_height + 1)));
      for (const std::array<int, 2>& terminal : symbols[t].terminals)
        stamp.terminals.push_back (stamp.toImage (static_cast<std::uint32_t> (terminal[0]),
                                                  static_cast<std::uint32_t> (terminal[1])));
      const std::uint32_t index = static_cast<std::uint32_t> (result.stamps.size ()) + 1;
      const pcl::RGB ink = inkColour (t, p.coloured_symbols);
      for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x)
          if (symbols[t].bitmap.ink (static_cast<int> (x), static_cast<int> (y))) {
            const std::array<std::uint32_t, 2> uv = stamp.toImage (x, y);
            result.image.at (static_cast<int> (uv[0]), static_cast<int> (uv[1])) = ink;
            result.stamp_of_pixel[static_cast<std::size_t> (uv[1]) * p.width + uv[0]] = index;
          }
      result.stamps.push_back (stamp);
      cell_of_stamp.push_back (c);
    }
  }

  // Wires: a stub from every terminal straight out to its cell's channel, then terminals of
  // different stamps paired nearest first (in a random order) and routed along the channels.
  if (p.wires) {
    Canvas canvas (result.image, inkColour (0, false));
    std::vector<ChannelPoint> ends;
    for (std::size_t s = 0; s < result.stamps.size (); ++s) {
      const CircuitStamp& stamp = result.stamps[s];
      const std::int64_t column = cell_of_stamp[s] % grid.columns;
      const std::int64_t row = cell_of_stamp[s] / grid.columns;
      for (const std::array<std::uint32_t, 2>& terminal : stamp.terminals) {
        ChannelPoint end;
        end.stamp = static_cast<int> (s);
        const std::int64_t u = terminal[0], v = terminal[1];
        if (u == stamp.u0 || u == stamp.u0 + stamp.box_width - 1) {
          const bool left = u == stamp.u0;
          end.vertical = true;
          end.line = left ? column : column + 1;
          end.segment = row;
          end.u = grid.columnLine (end.line);
          end.v = v;
          canvas.horizontal (left ? u - 1 : u + 1, end.u, v);
        }
        else {
          const bool top = v == stamp.v0;
          end.vertical = false;
          end.line = top ? row : row + 1;
          end.segment = column;
          end.u = u;
          end.v = grid.rowLine (end.line);
          canvas.vertical (u, top ? v - 1 : v + 1, end.v);
        }
        ends.push_back (end);
      }
    }
    // Terminals of one stamp on one segment: the first leaves by the first end, the last by
    // the last end.
    std::map<std::array<std::int64_t, 4>, std::vector<std::size_t>> on_segment;
    for (std::size_t i = 0; i < ends.size (); ++i)
      on_segment[{ends[i].stamp, ends[i].vertical ? 1 : 0, ends[i].line, ends[i].segment}]
          .push_back (i);
    for (const auto& entry : on_segment) {
      if (entry.second.size () < 2)
        continue;
      auto along = [&] (std::size_t i) { return ends[i].vertical ? ends[i].v : ends[i].u; };
      const auto [lowest, highest] = std::minmax_element (
          entry.second.begin (), entry.second.end (),
          [&] (std::size_t a, std::size_t b) { return along (a) < along (b); });
      ends[*lowest].forced_end = 0;
      ends[*highest].forced_end = 1;
    }
    std::mt19937 wiring = makeRandomStream (p.seed, 2);
    std::vector<std::size_t> order (ends.size ());
    for (std::size_t i = 0; i < order.size (); ++i)
      order[i] = i;
    shuffle (order, wiring);
    std::vector<bool> paired (ends.size (), false);
    const std::int64_t reach = 3 * cell;
    for (const std::size_t i : order) {
      if (paired[i])
        continue;
      std::size_t best = ends.size ();
      std::int64_t best_distance = std::numeric_limits<std::int64_t>::max ();
      for (const std::size_t j : order) {
        if (paired[j] || j == i || ends[j].stamp == ends[i].stamp)
          continue;
        const std::int64_t distance =
            std::abs (ends[i].u - ends[j].u) + std::abs (ends[i].v - ends[j].v);
        if (distance < best_distance) {
          best_distance = distance;
          best = j;
        }
      }
      if (best == ends.size () || best_distance > reach)
        continue;
      paired[i] = paired[best] = true;
      route (ends[i], ends[best], grid, canvas);
    }
  }

  // Noise, row by row from its own stream.
  if (p.noise_sigma > 0.0)
    for (std::uint32_t v = 0; v < p.height; ++v) {
      std::mt19937 noise = makeRandomStream (p.seed, 3, v);
      for (std::uint32_t u = 0; u < p.width; ++u) {
        pcl::RGB& pixel = result.image.at (static_cast<int> (u), static_cast<int> (v));
        for (std::uint8_t* channel : {&pixel.r, &pixel.g, &pixel.b}) {
          const double value = *channel + p.noise_sigma * standardNormal (noise);
          *channel = static_cast<std::uint8_t> (std::clamp (std::round (value), 0.0, 255.0));
        }
      }
    }
  return result;
}

} // namespace pcl_symmetry
