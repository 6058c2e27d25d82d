#include <pcl_symmetry/generation/random_stream.h>

namespace pcl_symmetry {

std::mt19937
makeRandomStream (std::uint32_t seed, std::uint32_t stream, std::uint64_t index)
{
  std::seed_seq sequence{seed, stream, static_cast<std::uint32_t> (index & 0xffffffffu),
                         static_cast<std::uint32_t> (index >> 32), 0x9e3779b9u};
  return std::mt19937 (sequence);
}

} // namespace pcl_symmetry
