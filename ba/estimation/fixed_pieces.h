// Work cut into two fixed pieces, run on one thread or two. The pieces are the same
// whatever the thread count and their results are combined by the caller in piece
// order, so the bits do not depend on the threads (the batched Schur step, the Schur
// covariance's Jacobian and marginals, adjust's points' record).
#ifndef BORESIGHT_BA_ESTIMATION_FIXED_PIECES_H_
#define BORESIGHT_BA_ESTIMATION_FIXED_PIECES_H_

#include <cstddef>
#include <thread>
#include <utility>

namespace boresight {

constexpr int kFixedPieces = 2;

// Items [first, second) of n that piece `piece` takes.
inline std::pair<size_t, size_t> PieceRange(size_t n, int piece) {
  return {n * piece / kFixedPieces, n * (piece + 1) / kFixedPieces};
}

// f(piece) for every piece: in order on one thread, or piece 0 here and the others on a
// second thread.
template <typename F>
void ForEachFixedPiece(int threads, F f) {
  if (threads < 2) {
    for (int piece = 0; piece < kFixedPieces; ++piece) f(piece);
    return;
  }
  std::thread other([&]() {
    for (int piece = 1; piece < kFixedPieces; ++piece) f(piece);
  });
  f(0);
  other.join();
}

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_FIXED_PIECES_H_
