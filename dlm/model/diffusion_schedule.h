#pragma once
// The noise schedule of the diffusion policy: DDPM training over T steps with
// the cosine schedule of Nichol & Dhariwal (2021), and DDIM sampling over a
// subset of those steps with a stochasticity eta (0: deterministic DDIM,
// 1: DDPM-like noise at every step).
//
// Plain numbers, no tensors: the network code reads alpha_bar from here.
// Immutable after construction; thread-safe.

#include <vector>

namespace s2t::dlm::model {

class DiffusionSchedule {
 public:
  /// T training steps (default 100). Throws std::invalid_argument for T < 2.
  explicit DiffusionSchedule(int steps = 100);

  int steps() const { return static_cast<int>(alpha_bar_.size()); }
  /// Cumulative signal fraction alpha_bar(t) for t in [0, T): x_t = sqrt(ab) x_0 + sqrt(1 - ab) eps.
  double alphaBar(int t) const { return alpha_bar_.at(t); }

  /// The DDIM time steps, `count` of them (1 <= count <= T), evenly spaced
  /// and descending from T - 1 to 0 (just T - 1 for a count of 1).
  std::vector<int> samplingSteps(int count) const;

  /// One DDIM update from step t to step t_prev (t_prev = -1: to the data).
  /// With x0_hat = (x_t - sqrt(1 - ab(t)) eps_hat) / sqrt(ab(t)):
  /// x_prev = signal * x0_hat + direction * eps_hat + noise * z, z ~ N(0, I).
  struct Update {
    double signal, direction, noise;
  };
  Update ddimUpdate(int t, int t_prev, double eta) const;

 private:
  std::vector<double> alpha_bar_;
};

}  // namespace s2t::dlm::model
