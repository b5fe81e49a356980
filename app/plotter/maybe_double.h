#pragma once

#include <cmath>
#include <limits>
#include <optional>

namespace apfm::plotter {

/// An optional double in the 8 bytes of the double (std::optional<double> takes 16): NaN stands
/// for "none". It is for values kept for every frame of a run that may last hours (FrameFacts),
/// where a measured NaN would mean "no value" anyway: a NaN given is none.
///
/// It reads as std::optional<double> does, with its names (has_value, value_or), so code written
/// for the one reads the other; it converts to and from std::optional<double>.
class MaybeDouble {
 public:
  constexpr MaybeDouble() noexcept = default;
  constexpr MaybeDouble(std::nullopt_t) noexcept {}                   // NOLINT: as std::optional's
  constexpr MaybeDouble(double value) noexcept : value_(value) {}     // NOLINT
  constexpr MaybeDouble(const std::optional<double>& value) noexcept  // NOLINT
      : value_(value ? *value : kNone) {}

  bool has_value() const noexcept { return !std::isnan(value_); }
  explicit operator bool() const noexcept { return has_value(); }
  /// The value; NaN when there is none (std::optional's * is undefined there).
  double operator*() const noexcept { return value_; }
  /// The value, or std::bad_optional_access when there is none.
  double value() const {
    if (!has_value()) throw std::bad_optional_access();
    return value_;
  }
  double value_or(double fallback) const noexcept { return has_value() ? value_ : fallback; }
  void reset() noexcept { value_ = kNone; }
  operator std::optional<double>() const noexcept {  // NOLINT: reads as the optional it stands for
    return has_value() ? std::optional<double>(value_) : std::nullopt;
  }

  /// Equal when both are none or both hold the same value (as two std::optional<double>).
  friend bool operator==(MaybeDouble a, MaybeDouble b) noexcept {
    return a.has_value() == b.has_value() && (!a.has_value() || a.value_ == b.value_);
  }

 private:
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double value_ = kNone;
};

}  // namespace apfm::plotter
