// numpy.gradient(y, x) with edge_order=1, one sample at a time over N signals on one grid:
// second-order central differences on a non-uniform grid inside, first-order one-sided at the two
// ends. It keeps the last two samples, so a signal of any length costs the same memory.
#pragma once

#include <array>
#include <cstddef>

namespace amr {

template <std::size_t N>
class GradientWindow {
 public:
  using Values = std::array<double, N>;

  // Adds the sample (x, y), x above the last; true when that gives the derivative at the sample
  // before it (every sample but the first), then written to `g`.
  bool push(double x, const Values& y, Values& g) {
    const bool ready = count_ >= 1;
    if (count_ >= 2) {
      const double hl = x_[1] - x_[0], hr = x - x_[1];
      for (std::size_t c = 0; c < N; ++c)
        g[c] = (hl * hl * y[c] - hr * hr * y_[0][c] + (hr * hr - hl * hl) * y_[1][c]) /
               (hl * hr * (hl + hr));
    } else if (ready) {
      for (std::size_t c = 0; c < N; ++c) g[c] = (y[c] - y_[1][c]) / (x - x_[1]);
    }
    x_[0] = x_[1];
    y_[0] = y_[1];
    x_[1] = x;
    y_[1] = y;
    ++count_;
    return ready;
  }
  long count() const { return count_; }  // samples added
  // The derivative at the last sample (one-sided; zero when there was only one).
  Values last() const {
    Values g{};
    if (count_ >= 2)
      for (std::size_t c = 0; c < N; ++c) g[c] = (y_[1][c] - y_[0][c]) / (x_[1] - x_[0]);
    return g;
  }

 private:
  std::array<double, 2> x_{};
  std::array<Values, 2> y_{};  // [0] before [1], the last
  long count_ = 0;
};

}  // namespace amr
