// Stream derivation and Box-Muller; see random.h for why not <random>'s distributions.
#include "ba/sim/random.h"

#include <cmath>
#include <vector>

namespace boresight {

RandomStream::RandomStream(uint64_t seed, uint64_t run, StreamPurpose purpose,
                           uint64_t pass) {
  // seed_seq takes 32-bit words: split every 64-bit input so no bits are lost.
  const uint64_t p = static_cast<uint64_t>(purpose);
  std::vector<uint32_t> words = {static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32),
                                 static_cast<uint32_t>(run),  static_cast<uint32_t>(run >> 32),
                                 static_cast<uint32_t>(p),    static_cast<uint32_t>(p >> 32)};
  if (pass > 0) {
    words.push_back(static_cast<uint32_t>(pass));
    words.push_back(static_cast<uint32_t>(pass >> 32));
  }
  std::seed_seq seq(words.begin(), words.end());
  engine_.seed(seq);
}

double RandomStream::Uniform() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double RandomStream::Gaussian() {
  // u1 in (0, 1] keeps log finite; u2 in [0, 1).
  const double u1 = static_cast<double>((engine_() >> 11) + 1) * 0x1.0p-53;
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace boresight
