#pragma once

#include <pcl_symmetry/exports.h>

#include <cstdint>
#include <random>

namespace pcl_symmetry {

/** \brief A std::mt19937 for one independent random stream of a generator.
  *
  * The engine is seeded through std::seed_seq from (\a seed, \a stream, \a index), so that
  * every piece of work that may run on its own thread (a scan line, a row of samples, one
  * object instance) draws from its own sequence. The output of a generator then depends on
  * the seed only, never on the number of OpenMP threads or on scheduling.
  *
  * \code
  * std::mt19937 rng = pcl_symmetry::makeRandomStream (seed, 2, row);  // stream 2: noise
  * std::normal_distribution<double> noise (0.0, sigma);
  * \endcode
  *
  * \param[in] seed the user's seed (--seed)
  * \param[in] stream which kind of randomness (placement, sampling, noise, ...), chosen by the
  *            generator so that changing one kind of work does not shift the others
  * \param[in] index the piece of work within the stream (row, instance, ...)
  */
PCL_SYMMETRY_EXPORT std::mt19937
makeRandomStream (std::uint32_t seed, std::uint32_t stream, std::uint64_t index = 0);

} // namespace pcl_symmetry
