// The polygon where a plane cuts a box.
#include "plane_box.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace vs::ui {

std::vector<glm::dvec3> plane_box_polygon(const SlicePlane& plane, const Box& box) {
    std::vector<glm::dvec3> points;
    const glm::dvec3 lo = box.lo, hi = box.hi;
    auto corner = [&](int i) { return glm::dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z); };
    // The 12 edges join corners that differ in one bit.
    for (int a = 0; a < 8; ++a)
        for (int bit = 1; bit < 8; bit <<= 1) {
            if (a & bit) continue;
            const glm::dvec3 p = corner(a), q = corner(a | bit);
            const double dp = glm::dot(p - plane.centre, plane.normal), dq = glm::dot(q - plane.centre, plane.normal);
            if ((dp > 0.0) == (dq > 0.0) || dp == dq) continue;
            points.push_back(p + (q - p) * (dp / (dp - dq)));
        }
    if (points.size() < 3) return {};
    glm::dvec3 mid(0.0);
    for (const auto& p : points) mid += p;
    mid /= double(points.size());
    auto angle = [&](const glm::dvec3& p) { return std::atan2(glm::dot(p - mid, plane.v), glm::dot(p - mid, plane.u)); };
    std::sort(points.begin(), points.end(), [&](const auto& a, const auto& b) { return angle(a) < angle(b); });
    return points;
}

}  // namespace vs::ui
