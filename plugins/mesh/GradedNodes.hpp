#pragma once
// Graded 1-D node distributions for the hull mesher: cell sizes that start at
// `first`, grow by `growth` each cell until they reach `largest`, then stay,
// scaled at the end so that the last node falls exactly on `to` (the scale
// stays within one cell's share, as the count is rounded to the nearer).
//
//   gradedNodes(0, 1, 0.01, 1.2, 0.1)   // 0, 0.0101, 0.0222, ... 1
//   gradedNodes(0, -1, 0.01, 1.2, 0.1)  // the same downwards: 0, -0.0101, ...
#include <vector>

namespace numels::mesh {

std::vector<double> gradedNodes(double from, double to, double first, double growth, double largest);

/// Nodes t_0 = 0 < ... < t_n = 1 whose spacing is that of `nodes` (their
/// distribution over [nodes.front(), nodes.back()], normalised).
std::vector<double> normalised(const std::vector<double>& nodes);

}  // namespace numels::mesh
