// Reproducible random streams for the simulator (DESIGN rule 7). A stream is named by
// (seed, run, purpose): std::mt19937_64 seeded through std::seed_seq, both of which the
// C++ standard specifies bit for bit, and Gaussians by our own Box-Muller (the standard
// leaves std::normal_distribution to the library), so a seed gives the same numbers on
// any conforming platform whose libm rounds log/cos/sqrt correctly (glibc does).
#ifndef BORESIGHT_BA_SIM_RANDOM_H_
#define BORESIGHT_BA_SIM_RANDOM_H_

#include <cstdint>
#include <random>

namespace boresight {

// What a stream is used for: each error family has its own stream so that switching one
// source off (or adding points) leaves the draws of the others unchanged, and the camera
// truth of run k is the same in every scenario simulated with the same seed.
enum class StreamPurpose : uint64_t {
  kCamera = 1,        // boresight angles, focal length
  kImages = 2,        // pointing error, star tracker, GPS (per image, in image order)
  kPoints = 3,        // catalogue errors of markers and check points (in point order)
  kObservations = 4,  // centroid noise, outliers (in observation order)
  kAttitudeSamples = 5,   // telemetry: star-tracker white and Gauss-Markov errors
  kEphemerisSamples = 6,  // telemetry: GPS errors of the ephemeris samples
};

class RandomStream {
 public:
  // pass > 0 names an independent set of draws for the same (seed, run, purpose); pass 0
  // is the stream of earlier versions, unchanged.
  RandomStream(uint64_t seed, uint64_t run, StreamPurpose purpose, uint64_t pass = 0);

  // Uniform in [0, 1) with 53 random bits.
  double Uniform();
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Standard normal by Box-Muller; one engine pair per draw (the sine twin is discarded
  // so that the number of engine calls per Gaussian is always two).
  double Gaussian();

 private:
  std::mt19937_64 engine_;
};

}  // namespace boresight

#endif  // BORESIGHT_BA_SIM_RANDOM_H_
