#include "synthetic/vertical_structure.hpp"

#include <cmath>

namespace tideplan {
namespace {

// Height above the bed over the water depth at the centre of each layer, surface first.
std::vector<double> centre_heights(const std::vector<double>& thickness) {
  std::vector<double> z;
  double top = 0;
  for (double f : thickness) {
    z.push_back(1 - (top + 0.5 * f));
    top += f;
  }
  return z;
}

}  // namespace

std::vector<double> VerticalStructure::thickness() const { return std::vector<double>(layers, 1.0 / layers); }

std::vector<double> VerticalStructure::profile() const {
  const std::vector<double> f = thickness(), z = centre_heights(f);
  std::vector<double> p(layers);
  double mean = 0;
  for (int k = 0; k < layers; ++k) mean += f[k] * (p[k] = std::pow(z[k], profile_exponent));
  for (double& x : p) x /= mean;
  return p;
}

std::vector<double> VerticalStructure::exchange() const {
  const std::vector<double> f = thickness(), z = centre_heights(f);
  std::vector<double> x(layers);
  double mean = 0;
  for (int k = 0; k < layers; ++k) mean += f[k] * (x[k] = 2 * z[k] - 1);
  for (double& v : x) v -= mean;
  return x;
}

void VerticalStructure::layer_currents(const StaggeredFlow& flow, int k, std::vector<float>& u,
                                       std::vector<float>& v) const {
  const double P = profile()[k], X = exchange()[k];
  auto one = [&](const std::vector<float>& mean, const std::vector<float>& seaward, const std::vector<float>& depth,
                 std::vector<float>& out) {
    out.resize(mean.size());
    for (std::size_t f = 0; f < mean.size(); ++f) {
      const double h = depth.empty() ? 0 : depth[f];
      const double e = seaward.empty() ? 0 : exchange_speed_mps * h / (h + exchange_depth_m) * X * seaward[f];
      out[f] = static_cast<float>(mean[f] * P + e);
    }
  };
  one(flow.u_mps, flow.u_seaward, flow.u_depth_m, u);
  one(flow.v_mps, flow.v_seaward, flow.v_depth_m, v);
}

}  // namespace tideplan
