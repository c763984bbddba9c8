#include "servotree/sim/shapes.hpp"

#include <cmath>
#include <stdexcept>

namespace servotree::sim {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Keeps the part of `poly` where normal . (x - point) >= 0 (Sutherland-Hodgman, one edge).
Polygon2 clip(const Polygon2& poly, const Eigen::Vector2d& point, const Eigen::Vector2d& normal) {
  Polygon2 out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % n];
    const double da = normal.dot(a - point);
    const double db = normal.dot(b - point);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

}  // namespace

ShapeKind shapeKindFromString(const std::string& t) {
  if (t == "square") return ShapeKind::kSquare;
  if (t == "circle") return ShapeKind::kCircle;
  if (t == "triangle") return ShapeKind::kTriangle;
  if (t == "hexagon") return ShapeKind::kHexagon;
  throw std::invalid_argument("unknown shape '" + t + "' (expected square, circle, triangle or hexagon)");
}

const char* toString(ShapeKind k) {
  switch (k) {
    case ShapeKind::kSquare: return "square";
    case ShapeKind::kCircle: return "circle";
    case ShapeKind::kTriangle: return "triangle";
    case ShapeKind::kHexagon: return "hexagon";
  }
  return "?";
}

Polygon2 regularPolygon(int sides, double apothem_m, double rotation_rad) {
  // Vertices sit between edge normals; the circumradius follows from the apothem.
  const double R = apothem_m / std::cos(M_PI / sides);
  Polygon2 p;
  for (int i = 0; i < sides; ++i) {
    const double a = rotation_rad + (2.0 * i - 1.0) * M_PI / sides;
    p.emplace_back(R * std::cos(a), R * std::sin(a));
  }
  return p;
}

Polygon2 shapeOutline(ShapeKind kind, double size_m, double clearance_m, int circle_sides) {
  switch (kind) {
    case ShapeKind::kSquare: return regularPolygon(4, size_m / 2 + clearance_m);
    case ShapeKind::kCircle: return regularPolygon(circle_sides, size_m / 2 + clearance_m);
    case ShapeKind::kTriangle: return regularPolygon(3, size_m / (2 * std::sqrt(3.0)) + clearance_m);
    case ShapeKind::kHexagon: return regularPolygon(6, size_m / 2 + clearance_m);
  }
  return {};
}

double circumradius(ShapeKind kind, double size_m) {
  switch (kind) {
    case ShapeKind::kSquare: return size_m / std::sqrt(2.0);
    case ShapeKind::kCircle: return size_m / 2;
    case ShapeKind::kTriangle: return size_m / std::sqrt(3.0);
    case ShapeKind::kHexagon: return size_m / std::sqrt(3.0);
  }
  return 0;
}

Polygon2 insetPolygon(const Polygon2& p, double d) {
  const std::size_t n = p.size();
  Polygon2 out;
  for (std::size_t i = 0; i < n; ++i) {
    // Vertex i lies on edges (i-1, i) and (i, i+1); each moves inward by d along its normal.
    const Eigen::Vector2d& prev = p[(i + n - 1) % n];
    const Eigen::Vector2d& cur = p[i];
    const Eigen::Vector2d& next = p[(i + 1) % n];
    const Eigen::Vector2d e0 = (cur - prev).normalized(), e1 = (next - cur).normalized();
    const Eigen::Vector2d n0(-e0.y(), e0.x()), n1(-e1.y(), e1.x());  // inward for counter-clockwise
    const double c = cross(e0, e1);
    if (std::abs(c) < 1e-12) {
      out.push_back(cur + d * n0);  // collinear neighbours: the vertex just moves in
      continue;
    }
    // cur + d n0 + s e0 = cur + d n1 + t e1, solved for s.
    const Eigen::Vector2d rhs = d * (n1 - n0);
    const double s_along = cross(rhs, e1) / c;
    out.push_back(cur + d * n0 + s_along * e0);
  }
  return out;
}

double polygonArea(const Polygon2& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

bool polygonContains(const Polygon2& p, const Eigen::Vector2d& x) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (cross(p[(i + 1) % p.size()] - p[i], x - p[i]) < 0) return false;
  return true;
}

std::vector<Polygon2> convexPiecesAroundHole(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                             const Polygon2& hole) {
  for (const auto& v : hole)
    if (!(v.x() > lo.x() && v.x() < hi.x() && v.y() > lo.y() && v.y() < hi.y()))
      throw std::invalid_argument("hole does not fit strictly inside its plate cell");
  const std::size_t n = hole.size();
  std::vector<Eigen::Vector2d> normal(n), bisector(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = hole[(i + 1) % n] - hole[i];
    normal[i] = Eigen::Vector2d(e.y(), -e.x()).normalized();
  }
  for (std::size_t i = 0; i < n; ++i) bisector[i] = (normal[(i + n - 1) % n] + normal[i]).normalized();
  const Polygon2 rect{{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
  std::vector<Polygon2> pieces;
  // The outward bisector rays from the hole's vertices split the outside into one convex wedge
  // per edge; each wedge clipped to the rectangle is one piece.
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = hole[i];
    const Eigen::Vector2d& b = hole[(i + 1) % n];
    Polygon2 piece = clip(rect, a, normal[i]);
    Eigen::Vector2d ma(-bisector[i].y(), bisector[i].x());
    if (ma.dot(b - a) < 0) ma = -ma;
    piece = clip(piece, a, ma);
    Eigen::Vector2d mb(-bisector[(i + 1) % n].y(), bisector[(i + 1) % n].x());
    if (mb.dot(a - b) < 0) mb = -mb;
    piece = clip(piece, b, mb);
    if (piece.size() >= 3 && polygonArea(piece) > 1e-10) pieces.push_back(piece);
  }
  return pieces;
}

}  // namespace servotree::sim
