// Two passes: the structure (rows and columns of every residual block, from the block
// sizes alone), then the values, each fixed piece of the residual blocks on its own
// thread with its own scratch.
#include "ba/estimation/jacobian_crs.h"

#include <ceres/cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>

#include <unordered_map>

#include "ba/estimation/fixed_pieces.h"
#include "ba/estimation/tangent_residual.h"

namespace boresight {
namespace {

struct Column {  // of a wanted block
  int first = 0, tangent = 0, ambient = 0;
  const ceres::Manifold* manifold = nullptr;
};

struct alignas(64) Scratch {  // one per thread, on its own cache lines
  TangentResidual eval;
  std::vector<TangentParameter> params;
};

}  // namespace

bool EvaluateJacobianCrs(ceres::Problem* problem, const std::vector<double*>& blocks,
                         int threads, ceres::CRSMatrix* jacobian) {
  std::unordered_map<const double*, int> wanted;
  std::vector<Column> columns;
  int n = 0;
  for (double* b : blocks) {
    Column c;
    c.first = n;
    c.ambient = problem->ParameterBlockSize(b);
    c.tangent = problem->ParameterBlockTangentSize(b);
    c.manifold = problem->GetManifold(b);
    wanted.emplace(b, static_cast<int>(columns.size()));
    columns.push_back(c);
    n += c.tangent;
  }
  std::vector<ceres::ResidualBlockId> ids;
  problem->GetResidualBlocks(&ids);
  // Structure, from the block sizes alone: each residual block's cost and loss, its
  // parameter blocks (flat, from param_of[i]) with their column block (-1: held), its
  // first row and its first value.
  const size_t nblocks = ids.size();
  std::vector<const ceres::CostFunction*> costs(nblocks);
  std::vector<const ceres::LossFunction*> losses(nblocks);
  std::vector<double*> param, scratch_params;
  std::vector<int> column_of_param;
  std::vector<size_t> param_of(nblocks + 1, 0), value_of(nblocks + 1, 0);
  std::vector<int> row_of(nblocks + 1, 0), width_of(nblocks, 0);
  for (size_t i = 0; i < nblocks; ++i) {
    costs[i] = problem->GetCostFunctionForResidualBlock(ids[i]);
    losses[i] = problem->GetLossFunctionForResidualBlock(ids[i]);
    problem->GetParameterBlocksForResidualBlock(ids[i], &scratch_params);
    for (double* b : scratch_params) {
      const auto it = wanted.find(b);
      param.push_back(b);
      column_of_param.push_back(it == wanted.end() ? -1 : it->second);
      if (it != wanted.end()) width_of[i] += columns[it->second].tangent;
    }
    param_of[i + 1] = param.size();
    const int nr = costs[i]->num_residuals();
    row_of[i + 1] = row_of[i] + nr;
    value_of[i + 1] = value_of[i] + static_cast<size_t>(nr) * width_of[i];
  }
  jacobian->num_rows = row_of.back();
  jacobian->num_cols = n;
  jacobian->rows.assign(jacobian->num_rows + 1, 0);
  jacobian->cols.assign(value_of.back(), 0);
  jacobian->values.assign(value_of.back(), 0.0);

  const auto evaluate = [&](size_t from, size_t to, Scratch* s) {
    for (size_t i = from; i < to; ++i) {
      double* const* params = param.data() + param_of[i];
      const int* column = column_of_param.data() + param_of[i];
      const size_t nb = param_of[i + 1] - param_of[i];
      s->params.resize(nb);
      for (size_t k = 0; k < nb; ++k) {
        TangentParameter& t = s->params[k];
        t.values = params[k];
        t.wanted = column[k] >= 0;
        if (!t.wanted) continue;
        const Column& c = columns[column[k]];
        t.ambient = c.ambient;
        t.tangent = c.tangent;
        t.manifold = c.manifold;
      }
      if (!s->eval.Evaluate(*costs[i], losses[i], s->params.data(), static_cast<int>(nb),
                            true))
        return false;
      const int nr = s->eval.rows();
      // Row a of block i: its values at value_of[i] + a * width, blocks in order.
      const int width = width_of[i];
      int offset = 0;
      for (size_t k = 0; k < nb; ++k) {
        if (column[k] < 0) continue;
        const Column& c = columns[column[k]];
        const double* j = s->eval.jacobian(static_cast<int>(k));
        for (int a = 0; a < nr; ++a) {
          const size_t at = value_of[i] + static_cast<size_t>(a) * width + offset;
          for (int t = 0; t < c.tangent; ++t) {
            jacobian->values[at + t] = j[a * c.tangent + t];
            jacobian->cols[at + t] = c.first + t;
          }
        }
        offset += c.tangent;
      }
      for (int a = 0; a < nr; ++a)
        jacobian->rows[row_of[i] + a + 1] =
            static_cast<int>(value_of[i] + static_cast<size_t>(a + 1) * width);
    }
    return true;
  };
  Scratch scratch[kFixedPieces];
  bool ok[kFixedPieces];
  ForEachFixedPiece(threads, [&](int piece) {
    const auto [from, to] = PieceRange(nblocks, piece);
    ok[piece] = evaluate(from, to, &scratch[piece]);
  });
  for (bool piece_ok : ok)
    if (!piece_ok) return false;
  return true;
}

}  // namespace boresight
