// naturalness_fid.cpp: the Frechet distance of the naturalness FIDs (naturalness.h), the one
// place that needs Eigen.
#include "naturalness.h"

#include "duet/error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>

namespace duet::stepspace {

double frechet_distance(const FeatureRows& a, const FeatureRows& b) {
    if (a.size() < 2 || b.size() < 2)
        throw Error("naturalness: FID needs at least 2 windows per set (got " + std::to_string(a.size()) + " and " + std::to_string(b.size()) + ")");
    const size_t d = a[0].size();
    auto to_matrix = [d](const FeatureRows& rows) {
        Eigen::MatrixXd m(Eigen::Index(rows.size()), Eigen::Index(d));
        for (size_t i = 0; i < rows.size(); ++i) {
            if (rows[i].size() != d) throw Error("naturalness: feature rows of different widths");
            for (size_t j = 0; j < d; ++j) m(Eigen::Index(i), Eigen::Index(j)) = rows[i][j];
        }
        return m;
    };
    const Eigen::MatrixXd A = to_matrix(a), B = to_matrix(b);
    const Eigen::RowVectorXd mu1 = A.colwise().mean(), mu2 = B.colwise().mean();
    const Eigen::MatrixXd Ac = A.rowwise() - mu1, Bc = B.rowwise() - mu2;
    const Eigen::MatrixXd C1 = Ac.transpose() * Ac / double(A.rows() - 1), C2 = Bc.transpose() * Bc / double(B.rows() - 1);
    // tr((C1 C2)^1/2) = tr((S C2 S)^1/2) with S = C1^1/2: S C2 S is symmetric, so its
    // eigenvalues are real; round-off negatives are clamped to 0.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> e1(C1);
    const Eigen::VectorXd s = e1.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    const Eigen::MatrixXd S = e1.eigenvectors() * s.asDiagonal() * e1.eigenvectors().transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> e2(S * C2 * S, Eigen::EigenvaluesOnly);
    const double tr_sqrt = e2.eigenvalues().cwiseMax(0.0).cwiseSqrt().sum();
    // >= 0 in exact arithmetic; identical sets come out a round-off below.
    return std::max(0.0, (mu1 - mu2).squaredNorm() + C1.trace() + C2.trace() - 2 * tr_sqrt);
}

double z_scored_fid(const FeatureRows& sample, const FeatureRows& reference) {
    if (reference.empty() || sample.empty()) return frechet_distance(sample, reference);  // throws with the counts
    const size_t d = reference[0].size();
    std::vector<double> mean(d, 0), std(d, 0);
    for (const auto& r : reference)
        for (size_t j = 0; j < d; ++j) mean[j] += r[j] / double(reference.size());
    for (const auto& r : reference)
        for (size_t j = 0; j < d; ++j) std[j] += (r[j] - mean[j]) * (r[j] - mean[j]) / double(reference.size());
    for (double& s : std) s = s > 1e-24 ? std::sqrt(s) : 1.0;
    auto z = [&](FeatureRows rows) {
        for (auto& r : rows)
            for (size_t j = 0; j < d && j < r.size(); ++j) r[j] = (r[j] - mean[j]) / std[j];
        return rows;
    };
    return frechet_distance(z(sample), z(reference));
}

} // namespace duet::stepspace
