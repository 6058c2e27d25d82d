#pragma once

/** \file circuit_image.h  A generated circuit-diagram-like image with known symmetries: a few
  * symbol bitmaps stamped many times at quarter turns and mirrored, joined by wires, with the
  * stamp of every ink pixel as ground truth (the image modality, thesis ch. 2.7). */

#include <pcl_symmetry/exports.h>
#include <pcl_symmetry/image/rgb_image.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_symmetry {

/** \brief What generateCircuitImage() draws.
  *
  * The image is cut into square cells of cell_size pixels, separated by one-pixel channels
  * (the cell boundaries, where wires run); stamps go into distinct cells chosen at random, at
  * a random offset that keeps at least \a margin white pixels between the stamp's box and the
  * channels. */
struct PCL_SYMMETRY_EXPORT CircuitImageParameters
{
  /** Image width and height, pixels; at least one cell plus two pixels each, at most 16384. */
  std::uint32_t width = 640, height = 480;
  /** How many symbol types are used: the first symbol_types of circuitSymbolNames (), in
    * [1, circuitSymbolNames ().size ()]. */
  int symbol_types = 5;
  /** Stamps of every type, >= 0; symbol_types * stamps_per_type must fit in the cells. */
  int stamps_per_type = 6;
  /** Stamps may be turned by quarter turns (each type cycles through the allowed transforms
    * in a shuffled order, so 6 stamps of a type show 6 different transforms when both
    * rotations and mirrors are on). */
  bool rotations = true;
  /** Stamps may be mirrored. */
  bool mirrors = true;
  /** Join symbol terminals by axis-aligned one-pixel wires that run in the channels between
    * cells (never through a stamp's box). Wires are background in the truth. */
  bool wires = true;
  /** Side of a square cell, pixels; at least the longest used symbol side + 2 * margin + 1. */
  std::uint32_t cell_size = 64;
  /** Minimum number of white pixels between a stamp's box and the channels, >= 1. */
  std::uint32_t margin = 6;
  /** false: all ink is black; true: every symbol type has its own dark colour (every channel
    * below 128, so still ink), wires stay black. */
  bool coloured_symbols = false;
  /** Standard deviation of the Gaussian noise added to every channel of every pixel (wires
    * and background included, after the truth is made), grey levels (0..255 scale), >= 0;
    * the result is rounded and clamped to [0, 255]. */
  double noise_sigma = 0.0;
  /** Seed: same parameters and seed give the same image, byte for byte. */
  std::uint32_t seed = 1;
};

/** \brief One stamped copy of a symbol.
  *
  * A symbol pixel (x, y) (column x, row y of its symbolWidth () x symbolHeight () bitmap) is
  * first mirrored when \a mirrored (x -> symbolWidth () - 1 - x, a left-right flip of the
  * bitmap), then turned \a quarter_turns times by 90 degrees counter-clockwise as seen in the
  * image (row 0 at the top: what pointed right points up after one turn; a w x h bitmap
  * becomes h x w and (x, y) -> (y, w - 1 - x)), then shifted by (u0, v0). This is an exact
  * pixel permutation: every stamp of a symbol is pixel-identical to the bitmap up to it. */
struct PCL_SYMMETRY_EXPORT CircuitStamp
{
  /** Index into CircuitImage::symbol_names / symbol_bitmaps. */
  int symbol = 0;
  /** 0..3, counter-clockwise as seen in the image. */
  int quarter_turns = 0;
  /** Mirrored (left-right in the symbol's frame, before the turns). */
  bool mirrored = false;
  /** Top-left pixel of the stamped box in the image. */
  std::uint32_t u0 = 0, v0 = 0;
  /** Size of the stamped box: the symbol's size, swapped for odd quarter_turns. */
  std::uint32_t box_width = 0, box_height = 0;
  /** Image pixels (u, v) where wires may attach: the ends of the symbol's leads, on the box
    * border, in the symbol's terminal order. */
  std::vector<std::array<std::uint32_t, 2>> terminals;

  /** \return the width of the untransformed symbol bitmap. */
  std::uint32_t
  symbolWidth () const
  {
    return quarter_turns % 2 == 0 ? box_width : box_height;
  }

  /** \return the height of the untransformed symbol bitmap. */
  std::uint32_t
  symbolHeight () const
  {
    return quarter_turns % 2 == 0 ? box_height : box_width;
  }

  /** \return the image pixel {u, v} of the symbol pixel (x, y), x < symbolWidth (),
    * y < symbolHeight (). */
  std::array<std::uint32_t, 2>
  toImage (std::uint32_t x, std::uint32_t y) const;
};

/** \brief A generated image and its ground truth. */
struct PCL_SYMMETRY_EXPORT CircuitImage
{
  /** width x height, white (255, 255, 255) background, dark ink, alpha 255, is_dense. */
  RgbImage image;
  /** Per pixel (index v * width + u): stamp index + 1 for the ink pixels of a stamp (its
    * non-background pixels), 0 elsewhere (background, wires). */
  std::vector<std::uint32_t> stamp_of_pixel;
  /** The stamps, type by type (all stamps of symbol 0 first), in stamp index order. */
  std::vector<CircuitStamp> stamps;
  /** Name of every used symbol type ("resistor", ...). */
  std::vector<std::string> symbol_names;
  /** The untransformed bitmap of every used symbol type, in its ink colour on white. */
  std::vector<RgbImage> symbol_bitmaps;
};

/** \brief The names of all symbols generateCircuitImage() can draw, in the order
  * CircuitImageParameters::symbol_types takes them:
  *  - "resistor" 32 x 12: a zigzag between two leads;
  *  - "diode" 28 x 16: a triangle pointing at a bar, between two leads;
  *  - "op_amp" 32 x 30: a triangle with a '-' and a '+' input (left) and an output (right);
  *  - "transistor" 28 x 28: an NPN transistor in a circle (base left, collector up, emitter
  *    down with an arrow);
  *  - "letter_f" 16 x 24: the letter F, a label without terminals;
  *  - "capacitor" 24 x 20: two plates between two leads;
  *  - "inductor" 32 x 12: four arcs between two leads;
  *  - "ground" 21 x 20: a lead and three bars.
  * Bodies are drawn with 2 px strokes (the transistor's circle, collector and emitter with
  * 1 px), leads with 1 px; only the lead ends (the terminals) touch the bitmap border. resistor,
  * diode, op_amp, transistor and letter_f have no symmetry among the 8 quarter-turn and mirror
  * transforms (every non-identity transform changes their pixels); capacitor and ground are
  * left-right symmetric. */
PCL_SYMMETRY_EXPORT const std::vector<std::string>&
circuitSymbolNames ();

/** \brief Draw a circuit-diagram-like image with known repeated symbols.
  *
  * \code
  * pcl_symmetry::CircuitImageParameters parameters;      // 640 x 480, 5 types x 6 stamps
  * parameters.seed = 7;
  * const pcl_symmetry::CircuitImage scene = pcl_symmetry::generateCircuitImage (parameters);
  * // scene.image: the RgbImage to detect on; scene.stamp_of_pixel: the truth per pixel
  * \endcode
  *
  * Randomness: makeRandomStream (seed, 1) places and transforms the stamps, (seed, 2) pairs
  * the terminals for wiring, (seed, 3, row) draws the noise of each row; all draws use
  * distributions implemented here, so the image does not depend on the standard library.
  *
  * \throws ParameterError "CircuitImageParameters::<name>: <why>" for a zero or too large
  *         size, symbol_types outside its range, negative stamps_per_type, more stamps than
  *         cells, a cell too small for the symbols, margin = 0, or a negative or non-finite
  *         noise_sigma. */
PCL_SYMMETRY_EXPORT CircuitImage
generateCircuitImage (const CircuitImageParameters& parameters);

} // namespace pcl_symmetry
