// The banded LU of the implicit steppers (integrate/banded.cpp) against Eigen's dense LU, for the
// web's bands (5 and 11, whose factor, sweeps and products have unrolled interiors), an uneven
// one, matrices just big enough for an interior, and matrices smaller than their band.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <tuple>

#include "integrate/banded.hpp"

using namespace opendraw;

TEST(BandMatrix, SolvesAsDenseLUDoes) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto [n, lower, upper] : {std::tuple{236, 5, 5}, std::tuple{60, 11, 11}, std::tuple{31, 2, 3}, std::tuple{4, 5, 5},
                                   std::tuple{9, 11, 11}, std::tuple{1, 5, 5}, std::tuple{11, 5, 5}, std::tuple{12, 5, 5},
                                   std::tuple{23, 11, 11}}) {
        BandMatrix A, B;
        A.resize(n, lower, upper);
        B.resize(n, lower, upper);
        Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = std::max(0, i - lower); j <= std::min(n - 1, i + upper); ++j) {
                // I - A - B is then diagonally dominant, as I - hC - h^2 K is on the web.
                A.at(i, j) = 0.3 * u(rng) / (lower + upper + 1);
                B.at(i, j) = 0.3 * u(rng) / (lower + upper + 1);
                dense(i, j) = (i == j ? 1.0 : 0.0) - A.at(i, j) - B.at(i, j);
            }
        BandMatrix M;
        M.assign_identity_minus(1.0, A, 1.0, B);
        ASSERT_TRUE(M.factor());
        Eigen::VectorXd b(n);
        for (int i = 0; i < n; ++i) b[i] = u(rng);
        const Eigen::VectorXd expected = dense.partialPivLu().solve(b);
        Eigen::VectorXd x = b;
        M.solve(x.data());
        // Both are backward stable on a well-conditioned matrix: agreement to rounding.
        EXPECT_LT((x - expected).cwiseAbs().maxCoeff(), 1e-13) << "n " << n << ", band " << lower << "/" << upper;
        Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
        A.multiply_add(2.0, x.data(), y.data());
        Eigen::MatrixXd a_dense = Eigen::MatrixXd::Zero(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = std::max(0, i - lower); j <= std::min(n - 1, i + upper); ++j) a_dense(i, j) = A.at(i, j);
        EXPECT_LT((y - 2.0 * a_dense * x).cwiseAbs().maxCoeff(), 1e-14);
    }
}
