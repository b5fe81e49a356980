#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace apfm::eval {

/// A NumPy `.npy` file (format versions 1.0 to 3.0) of numbers, read without Python: its shape
/// and its values widened to double, in C (row-major) order. Reads the little- and big-endian
/// integer and float types NumPy writes (`<i8`, `>f4`, `|u1`, ...); BARN's path_N.npy are
/// `<i8` of shape (n, 2), the grid cells (col, row) of a world's reference path.
class NpyArray {
 public:
  /// Reads `path`; throws apfm::Error "<path>: <what>" for a file that is not such an array.
  static NpyArray readFile(const std::string& path);
  /// Parses the bytes of a .npy file; `source` names it in errors.
  static NpyArray parse(std::string_view bytes, const std::string& source);

  const std::vector<std::size_t>& shape() const { return shape_; }
  const std::vector<double>& values() const { return values_; }
  /// Element (row, column) of a two-dimensional array (row < shape()[0], column < shape()[1]).
  double at(std::size_t row, std::size_t column) const { return values_[row * shape_[1] + column]; }

 private:
  std::vector<std::size_t> shape_;
  std::vector<double> values_;
};

}  // namespace apfm::eval
