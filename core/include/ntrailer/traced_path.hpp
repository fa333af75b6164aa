// The path an axle midpoint has traced: a polyline grown one point at a time, indexed by a
// Boost.Geometry R-tree of its segments, asked for the distance of a point to it (off-tracking).
#pragma once

#include <memory>
#include <optional>

namespace ntrailer {

class TracedPath {
 public:
  TracedPath();
  ~TracedPath();
  TracedPath(TracedPath&&) noexcept;
  TracedPath& operator=(TracedPath&&) noexcept;

  void append(double x, double y);
  /// The distance from (x, y) to the polyline when (x, y) is abreast of it, i.e. its nearest point
  /// is neither the first nor the last point of the polyline; none otherwise (or before 2 points).
  std::optional<double> abreast_distance(double x, double y) const;

 private:
  struct Index;
  std::unique_ptr<Index> index_;
};

}  // namespace ntrailer
