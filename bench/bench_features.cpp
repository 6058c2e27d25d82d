/** bench_features: wall-clock time of the feature stage against one NormalEstimationOMP pass
  * (k = 20) on the generated facade (250k and 1M points), at a fixed thread count.
  *
  *   bench_features [--threads=N] [Google Benchmark flags]
  *
  * Threads: --threads=N, else the environment variable PCL_SYMMETRY_BENCH_THREADS, else all
  * cores. Inputs are generated once per size (seed 1) and their normals estimated once, outside
  * the timed loops. */

#include "bench_common.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

using namespace pcl_symmetry::bench;

int g_threads = 1;

OurParameters
ourParameters ()
{
  OurParameters p;
  p.threads = static_cast<unsigned> (g_threads);
  return p;
}

struct Input
{
  Cloud::Ptr cloud;
  Normals::Ptr normals;
  Eigen::Vector3f viewpoint;
  Keypoints keypoints;
};

/** The facade of \a num_points points with its normals (and our keypoints), built once. */
const Input&
input (std::size_t num_points)
{
  static std::map<std::size_t, std::unique_ptr<Input>> cache;
  auto& slot = cache[num_points];
  if (!slot) {
    slot = std::make_unique<Input> ();
    slot->cloud = generatedFacade (num_points, 1);
    slot->viewpoint = viewpointOf (*slot->cloud);
    slot->normals = estimateNormals (slot->cloud, 20, g_threads, slot->viewpoint);
    slot->keypoints = detectOurs (slot->cloud, slot->normals, ourParameters ());
  }
  return *slot;
}

void
setCounters (benchmark::State& state, const Input& in)
{
  state.counters["points"] = static_cast<double> (in.cloud->size ());
  state.counters["threads"] = g_threads;
}

void
BM_NormalEstimationOMP (benchmark::State& state)
{
  const Input& in = input (static_cast<std::size_t> (state.range (0)));
  for (auto _ : state) {
    Normals::Ptr normals = estimateNormals (in.cloud, 20, g_threads, in.viewpoint);
    benchmark::DoNotOptimize (normals->data ());
  }
  setCounters (state, in);
}

void
BM_SlippageKeypoint (benchmark::State& state)
{
  const Input& in = input (static_cast<std::size_t> (state.range (0)));
  std::size_t count = 0;
  for (auto _ : state) {
    const Keypoints k = detectOurs (in.cloud, in.normals, ourParameters ());
    count = k.size ();
    benchmark::DoNotOptimize (k.indices.data ());
  }
  setCounters (state, in);
  state.counters["keypoints"] = static_cast<double> (count);
}

void
BM_RingCurvatureHistogram (benchmark::State& state)
{
  const Input& in = input (static_cast<std::size_t> (state.range (0)));
  for (auto _ : state) {
    const auto d =
        describeOurs (in.cloud, in.normals, in.keypoints, static_cast<unsigned> (g_threads));
    benchmark::DoNotOptimize (d.data ());
  }
  setCounters (state, in);
  state.counters["keypoints"] = static_cast<double> (in.keypoints.size ());
}

void
BM_FeatureStage (benchmark::State& state)
{
  const Input& in = input (static_cast<std::size_t> (state.range (0)));
  std::size_t count = 0;
  for (auto _ : state) {
    const Keypoints k = detectOurs (in.cloud, in.normals, ourParameters ());
    const auto d = describeOurs (in.cloud, in.normals, k, static_cast<unsigned> (g_threads));
    count = k.size ();
    benchmark::DoNotOptimize (d.data ());
  }
  setCounters (state, in);
  state.counters["keypoints"] = static_cast<double> (count);
}

void
sizes (benchmark::internal::Benchmark* b)
{
  b->Arg (250000)->Arg (1000000)->Unit (benchmark::kMillisecond)->UseRealTime ();
}

BENCHMARK (BM_NormalEstimationOMP)->Apply (sizes);
BENCHMARK (BM_SlippageKeypoint)->Apply (sizes);
BENCHMARK (BM_RingCurvatureHistogram)->Apply (sizes);
BENCHMARK (BM_FeatureStage)->Apply (sizes);

/** Remove --threads=N from argv (Google Benchmark rejects unknown flags). */
int
takeThreads (int& argc, char** argv)
{
  int threads = 0;
  if (const char* env = std::getenv ("PCL_SYMMETRY_BENCH_THREADS"))
    threads = std::atoi (env);
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp (argv[i], "--threads=", 10) == 0)
      threads = std::atoi (argv[i] + 10);
    else
      argv[out++] = argv[i];
  }
  argc = out;
  if (threads <= 0) {
#ifdef _OPENMP
    threads = omp_get_num_procs ();
#else
    threads = 1;
#endif
  }
  return threads;
}

} // namespace

int
main (int argc, char** argv)
{
  g_threads = takeThreads (argc, argv);
  setThreads (g_threads);
  benchmark::AddCustomContext ("threads", std::to_string (g_threads));
  benchmark::Initialize (&argc, argv);
  if (benchmark::ReportUnrecognizedArguments (argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks ();
  benchmark::Shutdown ();
  return 0;
}
