// The discrete Laplace problem of paper equations 1 and 2 on one regular grid over R:
// V = V_S on the focus shape S, V = V_R on ∂R, ΔV = 0 between.
//
// The focus boundary ∂S is treated at sub-cell accuracy with the symmetric discretisation
// of Gibou, Fedkiw, Cheng and Kang (2002): where a grid link crosses ∂S at a fraction θ of
// its length, the Dirichlet value V_S is applied at the crossing instead of at the next node.
// The matrix stays symmetric and positive definite (so conjugate gradients apply) and the
// solution is second-order accurate, so the focus boundary is not a staircase.
#pragma once

#include "geometry.hpp"
#include "shape.hpp"

#include <cstdint>
#include <vector>

namespace bubbles::warp {

inline constexpr double V_S = 0.1; // potential of the focus conductor S
inline constexpr double V_R = 0.0; // potential of the rectangle border ∂R

enum class NodeKind : uint8_t { unknown, focus, border };

enum Direction { east = 0, west = 1, north = 2, south = 3 };

// Geometry of a regular M×N node grid spanning R exactly (nodes on ∂R).
struct GridGeometry {
    int M = 0, N = 0;
    Rect R;
    double hx = 1, hy = 1;

    GridGeometry() = default;
    GridGeometry(int m, int n, const Rect& r)
        : M(m)
        , N(n)
        , R(r)
        , hx(r.width() / (m - 1))
        , hy(r.height() / (n - 1)) {}
    int index(int i, int j) const { return j * M + i; }
    double x(int i) const { return R.x0 + i * hx; }
    double y(int j) const { return R.y0 + j * hy; }
    size_t size() const { return static_cast<size_t>(M) * static_cast<size_t>(N); }
};

// The linear system A u = b over the unknown nodes, stored so that relaxation is a uniform
// five-point update: u is kept at 0 on every node that is not an unknown, and the rare
// links between two unknowns that pass through a thin part of S are corrected separately.
class FieldSystem {
public:
    // A grid link cut by ∂S: from node towards its neighbour in direction, at the fraction
    // theta of its length.
    struct Cut {
        int node;
        Direction direction;
        double theta;
    };

    FieldSystem() = default;
    FieldSystem(const Shape& S, const GridGeometry& grid) { rebuild(S, grid); }
    // Re-discretises for another S (or grid), reusing the storage: a warp is recomputed on
    // every edit, and fresh buffers would cost page faults each time.
    void rebuild(const Shape& S, const GridGeometry& grid);

    const GridGeometry& grid() const { return grid_; }
    NodeKind kind(int n) const { return kind_[n]; }
    const std::vector<NodeKind>& kinds() const { return kind_; }
    const std::vector<double>& rhs() const { return rhs_; }
    const std::vector<Cut>& cuts() const { return cuts_; }

    // out = A u (0 at nodes that are not unknowns).
    void apply(const double* u, double* out) const;
    // r = b − A u.
    void residual(const double* u, const double* b, double* r) const;
    // The same, returning ‖r‖ from the same pass.
    double residual_norm(const double* u, const double* b, double* r) const;
    // One Gauss–Seidel half-sweep over the nodes of one colour ((i + j) % 2 == colour),
    // over-relaxed by omega.
    void relax_colour(double* u, const double* b, int colour, double omega = 1.0) const;
    // Zeroes the entries of v at nodes that are not unknowns.
    void mask(double* v) const;

private:
    struct Link {
        int node, neighbour;
        double coef; // coupling the uniform stencil applies but the true matrix does not
    };
    // out = A u, or with Residual out = b − A u, over the whole grid in one branch-free pass
    // (unknown_ and b are 0 off the unknowns); returns the squared norm of out.
    template <bool Residual>
    double apply_affine(const double* u, const double* b, double* out) const;
    double neighbour_sum(const double* u, int n) const {
        return cx_ * (u[n + 1] + u[n - 1]) + cy_ * (u[n + grid_.M] + u[n - grid_.M]);
    }

    GridGeometry grid_;
    double cx_ = 1, cy_ = 1; // 1/hx², 1/hy²
    std::vector<NodeKind> kind_;
    std::vector<double> diag_, inv_diag_, rhs_;
    std::vector<double> unknown_; // 1 on the unknowns, 0 elsewhere
    std::vector<Cut> cuts_;
    std::vector<uint8_t> cut_flags_; // per node: bit d set when its link in direction d is cut
    std::vector<int> disagree_;      // scratch for rebuild()
    struct SpecialNode {
        int node;
        size_t first, last; // its links in broken_
    };
    std::vector<Link> broken_;                   // sorted by node
    std::vector<SpecialNode> special_[2];        // nodes with broken links, per colour
    ScanlineCrossings rows_, columns_;           // scratch for rebuild()
    mutable std::vector<double> special_before_; // scratch for relax_colour()
};

} // namespace bubbles::warp
