/** \file psym_coding.cpp  The pre-filter and the codec of .psym 2.0 payloads
  * (docs/psym_format.md, "Format 2.0"). Words are read and written byte by byte, little-endian,
  * whatever the host. */

#include <pcl_symmetry/filters/psym_coding.h>

#include <lzma.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace pcl_symmetry {

namespace {

/** xz's preset 6 (its default): measured on the generated facade (docs/psym_format.md),
  * preset 9 gave the same sizes, presets 1 and 3 2 % (UNCV) to 10 % (URSH) more. */
constexpr std::uint32_t kXzPreset = 6;

template <typename Word>
Word
loadWord (const char* at)
{
  Word value = 0;
  for (std::size_t b = 0; b < sizeof (Word); ++b)
    value = static_cast<Word> (
        value | (static_cast<Word> (static_cast<unsigned char> (at[b])) << (8 * b)));
  return value;
}

template <typename Word>
void
storeWord (Word value, char* at)
{
  for (std::size_t b = 0; b < sizeof (Word); ++b)
    at[b] = static_cast<char> (static_cast<unsigned char> (value >> (8 * b)));
}

/** 0, -1, 1, -2, ... (two's complement) -> 0, 1, 2, 3, ... */
template <typename Word>
Word
zigzag (Word value)
{
  const Word sign =
      (value >> (8 * sizeof (Word) - 1)) != 0 ? static_cast<Word> (~Word (0)) : Word (0);
  return static_cast<Word> (static_cast<Word> (value << 1) ^ sign);
}

template <typename Word>
Word
unzigzag (Word value)
{
  const Word sign = (value & 1u) != 0 ? static_cast<Word> (~Word (0)) : Word (0);
  return static_cast<Word> (static_cast<Word> (value >> 1) ^ sign);
}

/** Word i of plane d (of \a count) sits at d count + i; its byte b at b (3 count) + that. */
template <typename Word>
void
prefilter (const char* in, std::size_t count, char* out)
{
  constexpr std::size_t width = sizeof (Word);
  const std::size_t words = 3 * count;
  for (std::size_t d = 0; d < 3; ++d) {
    Word previous = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const Word value = loadWord<Word> (in + (3 * i + d) * width);
      const Word coded = zigzag (static_cast<Word> (value - previous));
      previous = value;
      const std::size_t word = d * count + i;
      for (std::size_t b = 0; b < width; ++b)
        out[b * words + word] = static_cast<char> (static_cast<unsigned char> (coded >> (8 * b)));
    }
  }
}

template <typename Word>
void
unprefilter (const char* in, std::size_t count, char* out)
{
  constexpr std::size_t width = sizeof (Word);
  const std::size_t words = 3 * count;
  for (std::size_t d = 0; d < 3; ++d) {
    Word previous = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t word = d * count + i;
      Word coded = 0;
      for (std::size_t b = 0; b < width; ++b) {
        const auto byte = static_cast<Word> (static_cast<unsigned char> (in[b * words + word]));
        coded = static_cast<Word> (coded | (byte << (8 * b)));
      }
      const Word value = static_cast<Word> (previous + unzigzag (coded));
      previous = value;
      storeWord (value, out + (3 * i + d) * width);
    }
  }
}

/** Runs prefilter<Word> or unprefilter<Word> for the word of \a width bytes. */
template <bool forward>
std::string
filterTriples (const char* data, std::size_t count, std::size_t width)
{
  std::string out (3 * count * width, '\0');
  const auto run = [&] (auto word) {
    using Word = decltype (word);
    if constexpr (forward)
      prefilter<Word> (data, count, out.data ());
    else
      unprefilter<Word> (data, count, out.data ());
  };
  switch (width) {
  case 1:
    run (std::uint8_t ());
    break;
  case 2:
    run (std::uint16_t ());
    break;
  case 4:
    run (std::uint32_t ());
    break;
  case 8:
    run (std::uint64_t ());
    break;
  default:
    throw std::invalid_argument ("psym pre-filter: width " + std::to_string (width) +
                                 " is not 1, 2, 4 or 8");
  }
  return out;
}

std::string
xzError (lzma_ret ret)
{
  switch (ret) {
  case LZMA_FORMAT_ERROR:
    return "not an .xz stream";
  case LZMA_OPTIONS_ERROR:
    return "unsupported .xz options";
  case LZMA_DATA_ERROR:
    return "damaged or truncated .xz stream";
  case LZMA_MEM_ERROR:
    return "out of memory decoding the .xz stream";
  default:
    return "liblzma error " + std::to_string (static_cast<int> (ret));
  }
}

std::string
xzEncode (const std::string& raw)
{
  lzma_options_lzma options;
  if (lzma_lzma_preset (&options, kXzPreset))
    throw std::runtime_error ("liblzma: preset " + std::to_string (kXzPreset) +
                              " is not supported");
  // No larger dictionary than the data: the decoder allocates what the header says.
  options.dict_size = static_cast<std::uint32_t> (std::clamp<std::uint64_t> (
      raw.size (), LZMA_DICT_SIZE_MIN, options.dict_size));
  lzma_filter filters[2] = {{LZMA_FILTER_LZMA2, &options}, {LZMA_VLI_UNKNOWN, nullptr}};
  std::string coded (lzma_stream_buffer_bound (raw.size ()), '\0');
  std::size_t written = 0;
  const lzma_ret ret = lzma_stream_buffer_encode (
      filters, LZMA_CHECK_NONE, nullptr,
      reinterpret_cast<const std::uint8_t*> (raw.data ()), raw.size (),
      reinterpret_cast<std::uint8_t*> (coded.data ()), &written, coded.size ());
  if (ret != LZMA_OK)
    throw std::runtime_error ("liblzma: coding " + std::to_string (raw.size ()) +
                              " bytes failed (" + xzError (ret) + ")");
  coded.resize (written);
  return coded;
}

} // namespace

std::string
prefilterTriples (const char* data, std::size_t count, std::size_t width)
{
  return filterTriples<true> (data, count, width);
}

std::string
unprefilterTriples (const char* data, std::size_t count, std::size_t width)
{
  return filterTriples<false> (data, count, width);
}

std::string
encodePsymPayload (const std::string& raw)
{
  std::string coded = raw.empty () ? std::string () : xzEncode (raw);
  const bool use_xz = !raw.empty () && coded.size () < raw.size ();
  std::string payload;
  payload.reserve (kPsymCodecHeaderSize + (use_xz ? coded.size () : raw.size ()));
  payload.push_back (static_cast<char> (use_xz ? PsymCodec::xz : PsymCodec::stored));
  std::uint64_t length = raw.size ();
  for (int i = 0; i < 8; ++i, length >>= 8)
    payload.push_back (static_cast<char> (static_cast<unsigned char> (length & 0xffu)));
  payload += use_xz ? coded : raw;
  return payload;
}

PsymCodedPayload
readPsymPayloadHeader (const char* payload, std::size_t size)
{
  if (size < kPsymCodecHeaderSize)
    throw std::runtime_error ("codec header truncated: " + std::to_string (size) + " of " +
                              std::to_string (kPsymCodecHeaderSize) + " bytes");
  PsymCodedPayload coded;
  const auto codec = static_cast<unsigned char> (payload[0]);
  if (codec > static_cast<unsigned char> (PsymCodec::xz))
    throw std::runtime_error ("unknown codec " + std::to_string (codec) + " (0 stored, 1 xz)");
  coded.codec = static_cast<PsymCodec> (codec);
  coded.raw_length = loadWord<std::uint64_t> (payload + 1);
  coded.coded = payload + kPsymCodecHeaderSize;
  coded.coded_size = size - kPsymCodecHeaderSize;
  return coded;
}

std::string
decodePsymPayload (const PsymCodedPayload& payload)
{
  if (payload.codec == PsymCodec::stored) {
    if (payload.raw_length != payload.coded_size)
      throw std::runtime_error ("stored payload: the codec header says " +
                                std::to_string (payload.raw_length) + " bytes, " +
                                std::to_string (payload.coded_size) + " follow");
    return std::string (payload.coded, payload.coded_size);
  }
  if (payload.raw_length > std::string ().max_size ())
    throw std::runtime_error ("raw length " + std::to_string (payload.raw_length) +
                              " does not fit in memory");
  std::string raw (static_cast<std::size_t> (payload.raw_length), '\0');
  lzma_stream stream = LZMA_STREAM_INIT;
  // One .xz stream (no LZMA_CONCATENATED): the decoder stops at its end.
  const lzma_ret init = lzma_stream_decoder (&stream, kPsymXzMemoryLimit, 0);
  if (init != LZMA_OK)
    throw std::runtime_error (xzError (init));
  const std::unique_ptr<lzma_stream, void (*) (lzma_stream*)> end (&stream, lzma_end);
  stream.next_in = reinterpret_cast<const std::uint8_t*> (payload.coded);
  stream.avail_in = payload.coded_size;
  stream.next_out = reinterpret_cast<std::uint8_t*> (raw.data ());
  stream.avail_out = raw.size ();
  // Once raw_length bytes are out, one byte more of room: the stream must end without it.
  std::uint8_t extra = 0;
  bool full = false;
  for (;;) {
    const lzma_ret ret = lzma_code (&stream, LZMA_FINISH);
    if (ret == LZMA_STREAM_END)
      break;
    if (ret == LZMA_MEMLIMIT_ERROR)
      throw std::runtime_error ("the .xz stream needs more than the " +
                                std::to_string (kPsymXzMemoryLimit) +
                                " bytes of memory this reader allows");
    if (ret == LZMA_BUF_ERROR) // no progress: the input ended before the stream
      throw std::runtime_error ("damaged or truncated .xz stream");
    if (ret != LZMA_OK)
      throw std::runtime_error (xzError (ret));
    if (stream.avail_out == 0) {
      if (full)
        break;
      full = true;
      stream.next_out = &extra;
      stream.avail_out = 1;
    }
  }
  if (full && stream.avail_out == 0)
    throw std::runtime_error ("the .xz stream decodes to more than the " +
                              std::to_string (payload.raw_length) +
                              " bytes the codec header says");
  if (!full && stream.avail_out != 0)
    throw std::runtime_error ("the .xz stream decodes to " + std::to_string (stream.total_out) +
                              " bytes, the codec header says " +
                              std::to_string (payload.raw_length));
  if (stream.avail_in != 0)
    throw std::runtime_error (std::to_string (stream.avail_in) +
                              " bytes after the end of the .xz stream");
  return raw;
}

} // namespace pcl_symmetry
