#pragma once
// twodof/runtime/shadow_set.hpp -- the shadow parameter set of the switching PI and the Smith
// predictor (TI DCL's staged update; runtime/pid2.hpp and rst.hpp keep their own, older form).
#include "twodof/runtime/status.hpp"

namespace twodof::runtime {

/// A shadow parameter set (TI DCL style): stage() from a background task validates and stores a
/// set K (fill(set) returns the validation status; a failed one leaves nothing pending), and
/// apply() at a sample boundary hands it to the controller's swap; a second stage() before the
/// swap is refused, so the sampling task never reads a half-written set.
template <class K>
class ShadowSet {
 public:
  template <class Fill>
  Status stage(Fill&& fill) {
    if (pending_.get()) return invalid("stage", "a staged parameter set is still pending");
    const Status s = fill(set_);
    if (s.ok()) pending_.set(true);
    return s;
  }
  /// stage() of a set validated elsewhere (status `checked`): stored only when valid.
  Status stage(const Status& checked, const K& k) {
    return stage([&](K& set) {
      if (checked.ok()) set = k;
      return checked;
    });
  }
  /// The swap (swap_in(set)) if a set is pending; false otherwise.
  template <class Swap>
  bool apply(Swap&& swap_in) {
    if (!pending_.get()) return false;
    swap_in(set_);
    pending_.set(false);
    return true;
  }

 private:
  K set_{};
  PendingFlag pending_{};
};

}  // namespace twodof::runtime
