#pragma once
// Minimal row-major image container (row 0 = top). No OpenCV here: common/ depends on Eigen only.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ooe {

struct Rgb8 {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

template <class T>
class Image {
 public:
  Image() = default;
  Image(int width, int height, T fill = T{})
      : width_(width), height_(height), data_(static_cast<size_t>(width) * height, fill) {}
  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return data_.empty(); }
  T& at(int col, int row) { return data_[static_cast<size_t>(row) * width_ + col]; }
  const T& at(int col, int row) const { return data_[static_cast<size_t>(row) * width_ + col]; }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  std::vector<T>& pixels() { return data_; }
  const std::vector<T>& pixels() const { return data_; }
  bool operator==(const Image&) const = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> data_;
};

using RgbImage = Image<Rgb8>;
using DepthImage = Image<float>;        // Metres along the optical axis; 0 = no return.
using InstanceImage = Image<uint16_t>;  // 0 background, 1 world, k + 2 object k (common/frame.h).

}  // namespace ooe
