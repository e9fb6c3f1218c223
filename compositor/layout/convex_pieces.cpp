#include "convex_pieces.hpp"

#include <algorithm>
#include <list>
#include <opencv2/imgproc.hpp>

namespace bubbles::layout {

using warp::Polygon;
using warp::Vec2;

namespace {

Polygon welded(const Polygon& in, double weld) {
    Polygon out;
    for (const Vec2& p : in) {
        if (!warp::is_finite(p)) continue;
        if (out.empty() || (p - out.back()).norm() >= weld) out.push_back(p);
    }
    while (out.size() > 1 && (out.front() - out.back()).norm() < weld) out.pop_back();
    return out;
}

double turn(const Vec2& a, const Vec2& b, const Vec2& c) {
    return warp::cross(b - a, c - b);
}

// p inside or on the triangle abc (counter-clockwise).
bool in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    return turn(a, b, p) >= 0 && turn(b, c, p) >= 0 && turn(c, a, p) >= 0;
}

// Ear clipping of a counter-clockwise polygon into index triangles.
std::vector<std::vector<int>> triangulate(const Polygon& poly) {
    std::vector<std::vector<int>> triangles;
    std::vector<int> ring(poly.size());
    for (size_t i = 0; i < poly.size(); ++i) ring[i] = static_cast<int>(i);
    size_t guard = 0;
    while (ring.size() > 3 && guard < poly.size() * poly.size()) {
        ++guard;
        const size_t n = ring.size();
        bool clipped = false;
        for (size_t i = 0; i < n && !clipped; ++i) {
            const int ia = ring[(i + n - 1) % n], ib = ring[i], ic = ring[(i + 1) % n];
            const Vec2 &a = poly[ia], &b = poly[ib], &c = poly[ic];
            if (turn(a, b, c) <= 0) continue; // reflex or flat: not an ear
            bool blocked = false;
            for (int j : ring) {
                if (j == ia || j == ib || j == ic) continue;
                if (in_triangle(poly[j], a, b, c)) {
                    blocked = true;
                    break;
                }
            }
            if (blocked) continue;
            triangles.push_back({ia, ib, ic});
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
            clipped = true;
        }
        if (!clipped) {
            // Only flat vertices or a numerically touching outline remain: drop the flattest
            // vertex, which loses no area worth colliding.
            size_t flattest = 0;
            double least = 1e300;
            for (size_t i = 0; i < n; ++i) {
                const double t = std::abs(
                    turn(poly[ring[(i + n - 1) % n]], poly[ring[i]], poly[ring[(i + 1) % n]]));
                if (t < least) least = t, flattest = i;
            }
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(flattest));
        }
    }
    if (ring.size() == 3 && turn(poly[ring[0]], poly[ring[1]], poly[ring[2]]) > 0)
        triangles.push_back(ring);
    return triangles;
}

bool convex(const Polygon& poly, const std::vector<int>& piece) {
    const size_t n = piece.size();
    for (size_t i = 0; i < n; ++i)
        if (turn(poly[piece[i]], poly[piece[(i + 1) % n]], poly[piece[(i + 2) % n]]) < -1e-9)
            return false;
    return true;
}

// The union of two pieces that share the directed edge u→v (in a) and v→u (in b), or
// empty when they do not.
std::vector<int> merged(const std::vector<int>& a, const std::vector<int>& b) {
    const size_t na = a.size(), nb = b.size();
    for (size_t i = 0; i < na; ++i) {
        const int u = a[i], v = a[(i + 1) % na];
        for (size_t j = 0; j < nb; ++j) {
            if (b[j] != v || b[(j + 1) % nb] != u) continue;
            // a from v round to u, then b from u's successor round to v's predecessor.
            std::vector<int> out;
            for (size_t k = 0; k < na; ++k) out.push_back(a[(i + 1 + k) % na]);
            for (size_t k = 2; k < nb; ++k) out.push_back(b[(j + k) % nb]);
            return out;
        }
    }
    return {};
}

} // namespace

Polygon simplify_outline(const Polygon& outline, double tolerance, double weld,
                         size_t max_vertices) {
    Polygon points = welded(outline, weld);
    if (points.size() < 3) return points;
    // approxPolyDP takes single precision; outlines are a few thousand units across.
    std::vector<cv::Point2f> in, out;
    for (const Vec2& p : points)
        in.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
    for (double eps = tolerance;; eps *= 1.5) {
        cv::approxPolyDP(in, out, eps, true);
        if (out.size() <= max_vertices || eps > 1e6) break;
    }
    Polygon result;
    for (const auto& p : out) result.emplace_back(double(p.x), double(p.y));
    return welded(result, weld);
}

std::vector<Polygon> convex_pieces(const Polygon& polygon, size_t max_piece_vertices,
                                   double min_area) {
    Polygon poly = welded(polygon, 1e-9);
    if (poly.size() < 3 || std::abs(warp::signed_area(poly)) < min_area) return {};
    if (warp::signed_area(poly) < 0) std::reverse(poly.begin(), poly.end());

    std::list<std::vector<int>> pieces;
    for (auto& t : triangulate(poly)) pieces.push_back(std::move(t));
    for (bool merging = true; merging;) {
        merging = false;
        for (auto a = pieces.begin(); a != pieces.end() && !merging; ++a)
            for (auto b = std::next(a); b != pieces.end(); ++b) {
                if (a->size() + b->size() - 2 > max_piece_vertices) continue;
                std::vector<int> m = merged(*a, *b);
                if (m.empty() || !convex(poly, m)) continue;
                *a = std::move(m);
                pieces.erase(b);
                merging = true;
                break;
            }
    }

    std::vector<Polygon> out;
    for (const auto& piece : pieces) {
        Polygon p;
        for (int i : piece) p.push_back(poly[i]);
        if (warp::signed_area(p) >= min_area) out.push_back(std::move(p));
    }
    return out;
}

} // namespace bubbles::layout
