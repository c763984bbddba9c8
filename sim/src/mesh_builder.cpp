#include "mesh_builder.hpp"

#include <cmath>

namespace servotree::sim::detail {
namespace {

void push(std::vector<Vertex>& out, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  out.push_back(Vertex{{float(p.x()), float(p.y()), float(p.z())}, {float(n.x()), float(n.y()), float(n.z())}});
}

void triangle(std::vector<Vertex>& out, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  push(out, a, n);
  push(out, b, n);
  push(out, c, n);
}

void prism(std::vector<Vertex>& out, const Polygon2& poly, double z0, double z1, bool smooth_sides) {
  const std::size_t n = poly.size();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    triangle(out, {poly[0].x(), poly[0].y(), z1}, {poly[i].x(), poly[i].y(), z1}, {poly[i + 1].x(), poly[i + 1].y(), z1});
    triangle(out, {poly[0].x(), poly[0].y(), z0}, {poly[i + 1].x(), poly[i + 1].y(), z0}, {poly[i].x(), poly[i].y(), z0});
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % n];
    const Eigen::Vector3d A0(a.x(), a.y(), z0), B0(b.x(), b.y(), z0), A1(a.x(), a.y(), z1), B1(b.x(), b.y(), z1);
    if (!smooth_sides) {
      triangle(out, A0, B0, B1);
      triangle(out, A0, B1, A1);
    } else {
      const Eigen::Vector3d na(a.x(), a.y(), 0), nb(b.x(), b.y(), 0);
      push(out, A0, na.normalized());
      push(out, B0, nb.normalized());
      push(out, B1, nb.normalized());
      push(out, A0, na.normalized());
      push(out, B1, nb.normalized());
      push(out, A1, na.normalized());
    }
  }
}

Polygon2 circle(double r, int sides) {
  Polygon2 p;
  for (int i = 0; i < sides; ++i) {
    const double a = 2 * M_PI * i / sides;
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

}  // namespace

std::vector<Vertex> buildMesh(const MeshSpec& m) {
  std::vector<Vertex> out;
  switch (m.kind) {
    case MeshSpec::Kind::kBox: {
      const Eigen::Vector3d h = m.half_extents_m;
      prism(out, {{-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}}, -h.z(), h.z(), false);
      break;
    }
    case MeshSpec::Kind::kPrism: prism(out, m.polygon, m.z_min_m, m.z_max_m, false); break;
    case MeshSpec::Kind::kCylinder: prism(out, circle(m.radius_m, 32), -m.length_m / 2, m.length_m / 2, true); break;
    case MeshSpec::Kind::kCapsule: {
      const int sides = 16, rings = 4;
      prism(out, circle(m.radius_m, sides), -m.length_m / 2, m.length_m / 2, true);
      // Hemispherical caps as latitude rings.
      for (int cap = 0; cap < 2; ++cap) {
        const double sign = cap == 0 ? 1.0 : -1.0;
        const double zc = sign * m.length_m / 2;
        for (int r = 0; r < rings; ++r) {
          const double t0 = M_PI / 2 * r / rings, t1 = M_PI / 2 * (r + 1) / rings;
          for (int s = 0; s < sides; ++s) {
            const double a0 = 2 * M_PI * s / sides, a1 = 2 * M_PI * (s + 1) / sides;
            auto pt = [&](double t, double a) {
              return Eigen::Vector3d(std::cos(t) * std::cos(a), std::cos(t) * std::sin(a), sign * std::sin(t));
            };
            const Eigen::Vector3d n00 = pt(t0, a0), n01 = pt(t0, a1), n10 = pt(t1, a0), n11 = pt(t1, a1);
            const Eigen::Vector3d c(0, 0, zc);
            auto P = [&](const Eigen::Vector3d& n) { return Eigen::Vector3d(c + m.radius_m * n); };
            if (sign > 0) {
              push(out, P(n00), n00); push(out, P(n01), n01); push(out, P(n11), n11);
              push(out, P(n00), n00); push(out, P(n11), n11); push(out, P(n10), n10);
            } else {
              push(out, P(n00), n00); push(out, P(n11), n11); push(out, P(n01), n01);
              push(out, P(n00), n00); push(out, P(n10), n10); push(out, P(n11), n11);
            }
          }
        }
      }
      break;
    }
  }
  return out;
}

}  // namespace servotree::sim::detail
