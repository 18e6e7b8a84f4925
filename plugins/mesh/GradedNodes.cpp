#include "GradedNodes.hpp"

#include <algorithm>
#include <cmath>

namespace numels::mesh {

std::vector<double> gradedNodes(double from, double to, double first, double growth, double largest) {
    const double span = std::abs(to - from);
    std::vector<double> sizes;
    double covered = 0, size = std::min(first, largest);
    while (covered < span) {
        // The last cell is kept if it is at least half filled; else the others stretch.
        if (!sizes.empty() && covered + 0.5 * size >= span) break;
        sizes.push_back(size);
        covered += size;
        size = std::min(size * growth, largest);
    }
    if (sizes.empty()) sizes.push_back(span);
    double total = 0;
    for (double s : sizes) total += s;
    const double direction = to >= from ? 1.0 : -1.0;
    std::vector<double> nodes{from};
    double at = 0;
    for (double s : sizes) {
        at += s * span / total;
        nodes.push_back(from + direction * at);
    }
    nodes.back() = to;
    return nodes;
}

std::vector<double> normalised(const std::vector<double>& nodes) {
    std::vector<double> t(nodes.size());
    const double a = nodes.front(), span = nodes.back() - nodes.front();
    for (std::size_t i = 0; i < nodes.size(); ++i) t[i] = (nodes[i] - a) / span;
    t.back() = 1.0;
    return t;
}

}  // namespace numels::mesh
