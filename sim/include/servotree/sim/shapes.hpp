// Planar shape geometry shared by physics and rendering: block footprints, hole outlines
// (footprint grown by the clearance) and the decomposition of a holed plate into convex pieces,
// which is how the shape-sorter lid is built (Bullet collides convex shapes robustly).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace servotree::sim {

using Polygon2 = std::vector<Eigen::Vector2d>;  ///< counter-clockwise vertices, metres

/// Block and hole profiles. The shipped scenes use the first three; the hexagon is the unseen
/// block of the robustness variations (variations.hpp), usable in any scene file.
enum class ShapeKind { kSquare, kCircle, kTriangle, kHexagon };

/// "square" / "circle" / "triangle" / "hexagon"; throws std::invalid_argument for anything else.
ShapeKind shapeKindFromString(const std::string& text);
const char* toString(ShapeKind kind);

/// Regular n-gon centred at the origin whose edges are `apothem_m` from the centre; the first
/// edge's outward normal points along +x rotated by `rotation_rad`.
Polygon2 regularPolygon(int sides, double apothem_m, double rotation_rad = 0.0);

/// Outline of a block's footprint (size_m: square side, circle diameter, triangle side, hexagon
/// width across flats) grown
/// outward by clearance_m on every side. Circles are polygons with `circle_sides` edges that
/// circumscribe the grown circle, so the hole is never smaller than asked.
Polygon2 shapeOutline(ShapeKind kind, double size_m, double clearance_m, int circle_sides = 32);

/// Radius of the smallest circle containing the footprint (grasp planning, placement spacing).
double circumradius(ShapeKind kind, double size_m);

/// Convex pieces covering rectangle [min, max] minus the convex `hole` (which must lie strictly
/// inside). Each piece is convex and counter-clockwise; together they tile the rectangle outside
/// the hole with no overlap.
std::vector<Polygon2> convexPiecesAroundHole(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m,
                                             const Polygon2& hole);

/// The convex counter-clockwise polygon with every edge moved inward by d_m (Bullet adds its
/// collision margin outside a hull's points; insetting by the margin keeps the faces in place).
Polygon2 insetPolygon(const Polygon2& convex_polygon, double d_m);

double polygonArea(const Polygon2& polygon);
bool polygonContains(const Polygon2& convex_polygon, const Eigen::Vector2d& point);

}  // namespace servotree::sim
