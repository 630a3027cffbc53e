#pragma once
// src/design/kept_values.hpp -- design-internal: the last few results of a pure function, kept
// by an exact key of its inputs.  A tuner (`twodof tune`) redesigns on every move of a knob,
// and parts of a design do not depend on the knob being dragged (auto's trade-off rows, the
// grid of h2hinf-pi's E2 quadratics): those parts are kept, so that a move computes only what
// the knob changes.  A kept value is exactly what computing it again would give (the key
// writes every input that it depends on, doubles in %a).
#include <cstddef>
#include <cstdio>
#include <list>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "twodof/lti/transfer_function.hpp"

namespace twodof::design_detail {

/// An exact text of inputs: doubles in hexadecimal (%a), so that two keys are equal exactly
/// when the inputs are.
class ExactKey {
 public:
  ExactKey& num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%a,", v);
    text_ += buf;
    return *this;
  }
  ExactKey& text(const std::string& s) {
    text_ += s;
    text_ += ',';
    return *this;
  }
  /// num/den, Ts and delay.
  ExactKey& tf(const TransferFunction& G) {
    for (double c : G.num().coeffs()) num(c);
    text_ += '/';
    for (double c : G.den().coeffs()) num(c);
    text_ += '/';
    return num(G.Ts()).num(G.delay());
  }
  const std::string& str() const { return text_; }

 private:
  std::string text_;
};

/// The last n values computed, by key, under a mutex (most recent first).
template <class V>
class KeptValues {
 public:
  explicit KeptValues(std::size_t n) : n_(n) {}
  /// The value kept under key, else compute() (outside the lock: a throw keeps nothing).
  template <class F>
  V get(const std::string& key, F&& compute) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      for (auto it = kept_.begin(); it != kept_.end(); ++it)
        if (it->first == key) {
          kept_.splice(kept_.begin(), kept_, it);
          return it->second;
        }
    }
    V v = compute();
    const std::lock_guard<std::mutex> lock(mutex_);
    kept_.emplace_front(key, v);
    if (kept_.size() > n_) kept_.pop_back();
    return v;
  }

 private:
  std::size_t n_;
  std::mutex mutex_;
  std::list<std::pair<std::string, V>> kept_;
};

}  // namespace twodof::design_detail
