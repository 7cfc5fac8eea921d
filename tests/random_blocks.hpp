#pragma once
// Random chains of three blocks for the tests of the block model: lengths uniform in
// [500, 5500) m, mean speeds in [0.2, 0.8) of the top speed, and (random_shapes) shapes drawn
// until every block's shape may stand where it is (block_shapes.hpp's placement rules).

#include <random>
#include <vector>

#include "inner/block_model.hpp"
#include "inner/block_shapes.hpp"

namespace ttsep::testing {

inline std::vector<detail::BlockSpec> random_specs(std::mt19937_64& rng, double v_top_mps) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<detail::BlockSpec> specs(3);
  for (int b = 0; b < 3; ++b) {
    specs[b].length_m = 500.0 + 5000.0 * u(rng);
    specs[b].time_s = specs[b].length_m / (v_top_mps * (0.2 + 0.6 * u(rng)));
    specs[b].first = b == 0;
    specs[b].final = b == 2;
  }
  return specs;
}

inline std::vector<detail::BlockShape> random_shapes(std::mt19937_64& rng) {
  using detail::BlockShape;
  std::vector<BlockShape> shapes(3);
  for (;;) {
    for (auto& sh : shapes) sh = static_cast<BlockShape>(rng() % detail::kShapeCount);
    bool fits = true;
    for (int b = 0; b < 3; ++b)
      fits = fits && detail::shape_fits(shapes[b], b, 3, b < 2 ? shapes[b + 1] : BlockShape::kTangent);
    if (fits) return shapes;
  }
}

}  // namespace ttsep::testing
