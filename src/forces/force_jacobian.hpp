// Jacobian of the summed node forces: dF_i/dr_j and dF_i/dv_j as 2x2 blocks for the nodes two
// either side (|i - j| <= 2, the reach of the bending term), all n nodes, ends included. Each force
// file that has a state-dependent force adds its own part beside the force (add_*_jacobian).
#pragma once

#include <algorithm>
#include <vector>

namespace opendraw {

struct ForceJacobian {
    static constexpr int kReach = 2;
    static constexpr int kBlocks = 2 * kReach + 1;
    int n = 0;
    std::vector<double> dq, dv;  // block (i, j) at ((i * kBlocks) + j - i + kReach) * 4, row-major
    std::vector<double> work;    // per-node scratch of the terms (the bending moments' gradients)

    void reset(int nodes) {
        n = nodes;
        const std::size_t size = static_cast<std::size_t>(nodes) * kBlocks * 4;
        if (dq.size() < size) dq.resize(size), dv.resize(size), work.resize(static_cast<std::size_t>(nodes) * 12);
        std::fill_n(dq.begin(), size, 0.0);
        std::fill_n(dv.begin(), size, 0.0);
    }
    double* q(int i, int j) { return &dq[(static_cast<std::size_t>(i) * kBlocks + (j - i + kReach)) * 4]; }
    double* v(int i, int j) { return &dv[(static_cast<std::size_t>(i) * kBlocks + (j - i + kReach)) * 4]; }
    const double* q(int i, int j) const { return &dq[(static_cast<std::size_t>(i) * kBlocks + (j - i + kReach)) * 4]; }
    const double* v(int i, int j) const { return &dv[(static_cast<std::size_t>(i) * kBlocks + (j - i + kReach)) * 4]; }
};

// block += s * A, A row-major 2x2.
inline void add_block(double* block, double s, const double* A) {
    for (int e = 0; e < 4; ++e) block[e] += s * A[e];
}

// A force +F(r_b - r_a, v_b - v_a) on node a and -F on node b, with dF/d(r_b - r_a) = A and
// dF/d(v_b - v_a) = B (either may be null): the four blocks it adds.
inline void add_pair_blocks(ForceJacobian& J, int a, int b, const double* A, const double* B) {
    if (A) {
        add_block(J.q(a, b), 1.0, A), add_block(J.q(a, a), -1.0, A);
        add_block(J.q(b, b), -1.0, A), add_block(J.q(b, a), 1.0, A);
    }
    if (B) {
        add_block(J.v(a, b), 1.0, B), add_block(J.v(a, a), -1.0, B);
        add_block(J.v(b, b), -1.0, B), add_block(J.v(b, a), 1.0, B);
    }
}

}  // namespace opendraw
