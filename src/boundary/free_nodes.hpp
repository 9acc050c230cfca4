// Unpacked copy of the free nodes, for the rare edits of the topology (events).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/web_state.hpp"

namespace opendraw {

struct FreeNodes {
    std::vector<double> x, y, vx, vy;

    static FreeNodes from(const Eigen::VectorXd& packed, PackedLayout lay) {
        FreeNodes f;
        const int k = lay.free_nodes;
        auto take = [&](int off) { return std::vector<double>(packed.data() + off, packed.data() + off + k); };
        f.x = take(lay.x());
        f.y = take(lay.y());
        f.vx = take(lay.vx());
        f.vy = take(lay.vy());
        return f;
    }

    Eigen::VectorXd pack(double phi0, double psi_end) const {
        const PackedLayout lay{static_cast<int>(x.size())};
        Eigen::VectorXd p(lay.dim());
        p[kPhi0] = phi0;
        p[kPsiEnd] = psi_end;
        for (int i = 0; i < lay.free_nodes; ++i) {
            p[lay.x() + i] = x[i];
            p[lay.y() + i] = y[i];
            p[lay.vx() + i] = vx[i];
            p[lay.vy() + i] = vy[i];
        }
        return p;
    }
};

}  // namespace opendraw
