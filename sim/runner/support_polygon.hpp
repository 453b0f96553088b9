#pragma once
// Support polygon of the feet in contact and the signed distance of a point to it (positive
// inside): the check that the measured ZMP stays in the support polygon.
#include <vector>

#include <Eigen/Core>

namespace cocarry::sim {

/// Convex hull (counter-clockwise, no repeated first point) of points in the plane.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

/// Signed distance of p to the convex polygon (CCW): > 0 inside, < 0 outside. -inf when the
/// polygon has fewer than 3 vertices.
double signed_distance(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

}  // namespace cocarry::sim
