#pragma once
// Counter-based random streams (Philox4x64, Random123): a stream is a pure function of (seed, stream id),
// so results never depend on thread count or on the order in which streams are used. No global state.
#include <Random123/boxmuller.hpp>
#include <Random123/philox.h>
#include <Random123/uniform.hpp>
#include <cstdint>

namespace roughcool {

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t stream_id) : key_{{seed, stream_id}} {}

  std::uint64_t next_u64() {
    if (used_ == 4) refill();
    return block_.v[used_++];
  }
  /// Uniform on (0, 1], never 0 (safe for logarithms).
  double uniform() { return r123::u01<double>(next_u64()); }
  /// Standard normal variate.
  double normal() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    const std::uint64_t a = next_u64(), b = next_u64();
    const r123::double2 z = r123::boxmuller(a, b);
    spare_ = z.y;
    have_spare_ = true;
    return z.x;
  }
  /// Position in the stream (number of 4-word blocks drawn), for checkpoints.
  std::uint64_t counter() const { return counter_; }

 private:
  void refill() {
    r123::Philox4x64::ctr_type ctr{{counter_++, 0, 0, 0}};
    block_ = r123::Philox4x64()(ctr, key_);
    used_ = 0;
  }
  r123::Philox4x64::key_type key_;
  r123::Philox4x64::ctr_type block_{};
  std::uint64_t counter_ = 0;
  int used_ = 4;
  double spare_ = 0;
  bool have_spare_ = false;
};

}  // namespace roughcool
