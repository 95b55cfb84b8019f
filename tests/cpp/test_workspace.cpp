// workspace.hpp (section 5, Fig. 11): axes, grid layout, bounds and voxels against brute force over the
// materialised points, determinism over thread counts, memory checks, progress and cancellation.
// Expected values: the scalar closed form asmkin::front_center and Mechanism::forward (tested elsewhere
// against the printed 4×4 product), the printed matrices of test_support.hpp, and cylinder lengths from
// the pin geometry of test_support.hpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "asmkin/workspace.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

WorkspaceGrid make_grid(std::size_t ns, std::size_t nr, std::size_t nf, std::size_t np = 1,
                        Sampling by = Sampling::cylinder) {
    WorkspaceGrid g;
    g.n_steer = ns;
    g.n_rear = nr;
    g.n_front = nf;
    g.n_roll = np;
    g.by = by;
    return g;
}

const char* name_of(Sampling by) { return by == Sampling::angle ? "angle" : "cylinder"; }

struct Materialised {
    std::vector<double> points, joints, poses;
    std::size_t n = 0;
    Eigen::Vector3d point(std::size_t i) const { return {points[3 * i], points[3 * i + 1], points[3 * i + 2]}; }
};

Materialised materialise(const Mechanism& m, const WorkspaceGrid& g, bool joints = true, bool poses = false,
                         unsigned threads = 0) {
    Materialised w;
    w.n = g.size();
    w.points.assign(3 * w.n, nan_);
    if (joints) w.joints.assign(4 * w.n, nan_);
    if (poses) w.poses.assign(16 * w.n, nan_);
    workspace(m, g, w.points.data(), joints ? w.joints.data() : nullptr, poses ? w.poses.data() : nullptr, threads);
    return w;
}

// Brute-force extremes of the points.
std::pair<Eigen::Vector3d, Eigen::Vector3d> extremes(const Materialised& w) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(inf_), hi = Eigen::Vector3d::Constant(-inf_);
    for (std::size_t i = 0; i < w.n; ++i) {
        lo = lo.cwiseMin(w.point(i));
        hi = hi.cwiseMax(w.point(i));
    }
    return {lo, hi};
}

double rear_len(const Mechanism& m, double t) { return std::sqrt(rear_sq(m.rear_pitch(), t)); }
double front_len(const Mechanism& m, double t) { return std::sqrt(front_sq(m.front_pitch(), t)); }
double bc_len(const Mechanism& m, double phi) { return std::sqrt(steer_right_sq(m.steer(), phi)); }
double ad_len(const Mechanism& m, double phi) { return std::sqrt(steer_left_sq(m.steer(), phi)); }

// ¹T₅ from the printed eqs. (2)–(5).
Eigen::Matrix4d printed_1T5(const ChainLengths& L, const JointAngles& q) {
    return paper_eq2(L.l1, q.theta_r) * paper_eq3(L.l2, q.phi) * paper_eq4(L.l3, q.psi) * paper_eq5(L.l4, q.theta_f);
}

}  // namespace

TEST_CASE("workspace: WorkspaceGrid::size counts and errors", "[workspace]") {
    CHECK(make_grid(3, 5, 7, 2).size() == 210);
    CHECK(make_grid(1, 1, 1).size() == 1);
    CHECK(make_grid(max_axis_samples, 1, 1).size() == max_axis_samples);
    for (const char* name : {"n_steer", "n_rear", "n_front", "n_roll"}) {
        WorkspaceGrid zero = make_grid(2, 2, 2, 2), big = make_grid(2, 2, 2, 2);
        auto field = [name](WorkspaceGrid& g) -> std::size_t& {
            const std::string n = name;
            return n == "n_steer" ? g.n_steer : n == "n_rear" ? g.n_rear : n == "n_front" ? g.n_front : g.n_roll;
        };
        field(zero) = 0;
        field(big) = max_axis_samples + 1;
        ASMKIN_CHECK_THROWS_CONTAINING(zero.size(), std::invalid_argument, name);
        ASMKIN_CHECK_THROWS_CONTAINING(big.size(), std::invalid_argument, name);
    }
    // 2^96 and 2^88 samples: beyond size_t.
    const std::size_t s24 = max_axis_samples, s22 = std::size_t{1} << 22;
    CHECK_THROWS_AS(make_grid(s22, s22, s22, s22).size(), std::overflow_error);
    CHECK(make_grid(s24, s24, std::size_t{1} << 15, 1).size() == std::size_t{1} << 63);
    // The axes validate the counts too.
    const Mechanism m = paper_like_parts().make();
    CHECK_THROWS_AS(workspace_axes(m, make_grid(2, 0, 2)), std::invalid_argument);
}

TEST_CASE("workspace: axes by angle are linspace with exact ends, one sample neutral", "[workspace][axes]") {
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        const JointRanges& r = m.joint_ranges();
        const RollLimits& roll = m.roll_limits();
        for (std::size_t n : {1, 2, 3, 7, 50}) {
            INFO("n = " << n);
            const WorkspaceAxes x = workspace_axes(m, make_grid(n, n, n, n, Sampling::angle));
            const std::vector<std::tuple<const char*, const std::vector<double>*, double, double>> axes = {
                {"theta_r", &x.theta_r, r.rear_pitch.lo, r.rear_pitch.hi},
                {"phi", &x.phi, r.steer.lo, r.steer.hi},
                {"psi", &x.psi, roll.lo, roll.hi},
                {"theta_f", &x.theta_f, r.front_pitch.lo, r.front_pitch.hi}};
            for (const auto& [name, v, lo, hi] : axes) {
                INFO(name);
                REQUIRE(v->size() == n);
                if (n == 1) {
                    CHECK((*v)[0] == 0.0);
                    continue;
                }
                CHECK(v->front() == lo);
                CHECK(v->back() == hi);
                const double step = (hi - lo) / static_cast<double>(n - 1);  // numpy.linspace's form
                for (std::size_t i = 0; i < n; ++i) {
                    CHECK(close_abs((*v)[i], lo + static_cast<double>(i) * step, 1e-15));
                }
            }
        }
    }
}

TEST_CASE("workspace: axes by cylinder spread the lengths evenly", "[workspace][axes]") {
    for (const auto& [label, mech] : test_mechanisms()) {
        INFO(label);
        const Mechanism& m = mech;  // a lambda cannot capture a structured binding in C++17
        const JointRanges& r = m.joint_ranges();
        for (std::size_t n : {2, 3, 4, 9, 32, 33}) {
            INFO("n = " << n);
            const WorkspaceAxes x = workspace_axes(m, make_grid(n, n, n, 1, Sampling::cylinder));
            // Pitch: the cylinder's length evenly from l(lo) to l(hi).
            for (int which = 0; which < 2; ++which) {
                const std::vector<double>& v = which == 0 ? x.theta_r : x.theta_f;
                const JointRange& jr = which == 0 ? r.rear_pitch : r.front_pitch;
                auto len = [&](double t) { return which == 0 ? rear_len(m, t) : front_len(m, t); };
                INFO((which == 0 ? "theta_r" : "theta_f"));
                REQUIRE(v.size() == n);
                CHECK(v.front() == jr.lo);
                CHECK(v.back() == jr.hi);
                const double l0 = len(jr.lo), l1 = len(jr.hi);
                for (std::size_t i = 0; i < n; ++i) {
                    if (i > 0) CHECK(v[i] > v[i - 1]);
                    const double expected = l0 + (l1 - l0) * static_cast<double>(i) / static_cast<double>(n - 1);
                    CHECK(close_abs(len(v[i]), expected, 1e-12));
                }
            }
            // Steer: symmetric; the extending cylinder's elongation evenly from 0 to full on each side.
            const std::vector<double>& phi = x.phi;
            REQUIRE(phi.size() == n);
            CHECK(phi.front() == r.steer.lo);
            CHECK(phi.back() == r.steer.hi);
            const double bc0 = bc_len(m, 0.0), ad0 = ad_len(m, 0.0);
            const double full_bc = bc_len(m, r.steer.hi) - bc0, full_ad = ad_len(m, r.steer.lo) - ad0;
            CHECK(full_bc > 0.0);
            CHECK(full_ad > 0.0);
            for (std::size_t i = 0; i < n; ++i) {
                CHECK(close_abs(phi[i], -phi[n - 1 - i], 1e-13));  // exactly: a separate case below
                const double u = std::abs(-1.0 + 2.0 * static_cast<double>(i) / static_cast<double>(n - 1));
                if (phi[i] > 0) CHECK(close_abs(bc_len(m, phi[i]) - bc0, u * full_bc, 1e-12));
                if (phi[i] < 0) CHECK(close_abs(ad_len(m, phi[i]) - ad0, u * full_ad, 1e-12));
            }
            if (n % 2 == 1) CHECK(phi[n / 2] == 0.0);
        }
        const WorkspaceAxes one = workspace_axes(m, make_grid(1, 1, 1, 1, Sampling::cylinder));
        CHECK(one.theta_r == std::vector<double>{0.0});
        CHECK(one.phi == std::vector<double>{0.0});
        CHECK(one.psi == std::vector<double>{0.0});
        CHECK(one.theta_f == std::vector<double>{0.0});
    }
}

TEST_CASE("workspace: steer samples by cylinder are exactly symmetric", "[workspace][axes]") {
    // workspace.hpp: "as l_AD(φ) = l_BC(−φ) the samples are symmetric in φ".
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        std::vector<std::size_t> asymmetric;
        for (std::size_t n = 2; n <= 64; ++n) {
            const std::vector<double> phi = workspace_axes(m, make_grid(n, 1, 1, 1, Sampling::cylinder)).phi;
            for (std::size_t i = 0; i < n; ++i) {
                if (phi[i] != -phi[n - 1 - i]) {
                    asymmetric.push_back(n);
                    break;
                }
            }
        }
        INFO("n_steer with phi[i] != -phi[n-1-i]: " << ::Catch::Detail::stringify(asymmetric));
        CHECK(asymmetric.empty());
    }
}

TEST_CASE("workspace: roll axis and roll errors", "[workspace][axes]") {
    const Mechanism m = paper_like_parts().make();
    const RollLimits& roll = m.roll_limits();
    for (Sampling by : {Sampling::angle, Sampling::cylinder}) {
        INFO(name_of(by));
        WorkspaceGrid g = make_grid(1, 1, 1, 5, by);
        std::vector<double> psi = workspace_axes(m, g).psi;
        REQUIRE(psi.size() == 5);
        CHECK(psi.front() == roll.lo);
        CHECK(psi.back() == roll.hi);
        for (std::size_t i = 0; i < 5; ++i) CHECK(close_abs(psi[i], roll.lo + i * (roll.hi - roll.lo) / 4, 1e-15));
        g.roll = std::array<double, 2>{-0.3, 0.1};
        psi = workspace_axes(m, g).psi;
        CHECK(psi.front() == -0.3);
        CHECK(psi.back() == 0.1);
        CHECK(close_abs(psi[2], -0.1, 1e-15));
        g.n_roll = 1;
        CHECK(close_abs(workspace_axes(m, g).psi.at(0), -0.1, 1e-16));  // the middle of an explicit interval
        g.roll.reset();
        CHECK(workspace_axes(m, g).psi == std::vector<double>{0.0});
        for (const std::array<double, 2>& bad : {std::array<double, 2>{-1.0, 0.0}, std::array<double, 2>{0.0, 0.51},
                                                 std::array<double, 2>{0.3, 0.1}, std::array<double, 2>{0.0, nan_}}) {
            WorkspaceGrid b = make_grid(2, 2, 2, 3, by);
            b.roll = bad;
            ASMKIN_CHECK_THROWS_CONTAINING(workspace_axes(m, b), std::invalid_argument, "roll");
            ASMKIN_CHECK_THROWS_CONTAINING(workspace_bounds(m, b), std::invalid_argument, "roll");
            ASMKIN_CHECK_THROWS_CONTAINING(workspace_voxels(m, b, 0.05), std::invalid_argument, "roll");
            std::vector<double> p(3 * b.size());
            ASMKIN_CHECK_THROWS_CONTAINING(workspace(m, b, p.data(), nullptr, nullptr), std::invalid_argument, "roll");
        }
    }
}

TEST_CASE("workspace: points, joints and poses against the scalar closed form", "[workspace][layout]") {
    for (const auto& [label, m] : test_mechanisms()) {
        for (Sampling by : {Sampling::angle, Sampling::cylinder}) {
            INFO(label << ", by " << name_of(by));
            const WorkspaceGrid g = make_grid(5, 4, 6, 3, by);
            const Materialised w = materialise(m, g, true, true);
            const WorkspaceAxes x = workspace_axes(m, g);
            REQUIRE(w.n == std::size_t{4} * 5 * 3 * 6);
            double worst_point = 0.0, worst_pose = 0.0;
            std::size_t i = 0;
            for (std::size_t ir = 0; ir < 4; ++ir)
                for (std::size_t is = 0; is < 5; ++is)
                    for (std::size_t ip = 0; ip < 3; ++ip)
                        for (std::size_t f = 0; f < 6; ++f, ++i) {
                            REQUIRE(i == ((ir * 5 + is) * 3 + ip) * 6 + f);
                            const JointAngles q{x.theta_r[ir], x.phi[is], x.psi[ip], x.theta_f[f]};
                            CHECK(w.joints[4 * i + 0] == q.theta_r);
                            CHECK(w.joints[4 * i + 1] == q.phi);
                            CHECK(w.joints[4 * i + 2] == q.psi);
                            CHECK(w.joints[4 * i + 3] == q.theta_f);
                            CHECK(m.within_limits(q));
                            worst_point = std::max(worst_point, max_abs_diff(w.point(i), front_center(m.chain(), q)));
                            worst_point = std::max(worst_point, max_abs_diff(w.point(i), m.front_center(q)));
                            const Eigen::Matrix4d T =
                                Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(&w.poses[16 * i]);
                            worst_pose = std::max(worst_pose, max_abs_diff(T, m.forward(q)));  // rear pose identity
                            worst_pose = std::max(worst_pose, max_abs_diff(T, printed_1T5(m.chain(), q)));
                            for (int a = 0; a < 3; ++a) CHECK(T(a, 3) == w.points[3 * i + a]);
                            CHECK(T(3, 0) == 0.0);
                            CHECK(T(3, 1) == 0.0);
                            CHECK(T(3, 2) == 0.0);
                            CHECK(T(3, 3) == 1.0);
                        }
            CHECK(worst_point <= 1e-12);
            CHECK(worst_pose <= 1e-12);
            // Optional outputs: the points alone are the same.
            const Materialised p = materialise(m, g, false, false);
            CHECK(p.points == w.points);
        }
    }
}

TEST_CASE("workspace: identical bit for bit whatever the thread count", "[workspace][threads]") {
    const Mechanism m = paper_like_parts().make();
    for (Sampling by : {Sampling::angle, Sampling::cylinder}) {
        INFO(name_of(by));
        const WorkspaceGrid g = make_grid(9, 7, 13, 5, by);
        const Materialised w1 = materialise(m, g, true, true, 1);
        const WorkspaceBounds b1 = workspace_bounds(m, g, 1);
        const WorkspaceVoxels v1 = workspace_voxels(m, g, 0.01, 1);
        for (unsigned t : {0u, 2u, 3u}) {
            INFO("threads = " << t);
            const Materialised w = materialise(m, g, true, true, t);
            CHECK(w.points == w1.points);
            CHECK(w.joints == w1.joints);
            CHECK(w.poses == w1.poses);
            const WorkspaceBounds b = workspace_bounds(m, g, t);
            CHECK(b.min == b1.min);
            CHECK(b.max == b1.max);
            CHECK(b.count == b1.count);
            const WorkspaceVoxels v = workspace_voxels(m, g, 0.01, t);
            CHECK(v.origin == v1.origin);
            CHECK(v.shape == v1.shape);
            CHECK(v.bits == v1.bits);
        }
    }
}

TEST_CASE("workspace_bounds equal the extremes of the materialised points", "[workspace][bounds]") {
    const std::vector<std::array<std::size_t, 4>> grids = {
        // n_steer, n_rear, n_front, n_roll
        {1, 1, 1, 1}, {2, 2, 2, 2}, {3, 3, 3, 3},   {1, 1, 2, 1},  {1, 1, 3, 1},    {5, 4, 1, 3},
        {7, 3, 2, 5}, {4, 6, 3, 4}, {11, 5, 17, 3}, {9, 9, 64, 1}, {3, 2, 1000, 2}, {1, 2, 200001, 1}};
    const std::vector<std::optional<std::array<double, 2>>> rolls = {std::nullopt, std::array<double, 2>{-0.3, 0.2},
                                                                     std::array<double, 2>{0.1, 0.35},
                                                                     std::array<double, 2>{0.2, 0.2}};
    for (const auto& [label, m] : test_mechanisms()) {
        for (Sampling by : {Sampling::angle, Sampling::cylinder}) {
            for (const auto& gg : grids) {
                for (const auto& roll : rolls) {
                    WorkspaceGrid g = make_grid(gg[0], gg[1], gg[2], gg[3], by);
                    g.roll = roll;
                    INFO(label << ", by " << name_of(by) << ", grid " << gg[0] << "x" << gg[1] << "x" << gg[2] << "x"
                               << gg[3] << (roll ? ", explicit roll" : ""));
                    const Materialised w = materialise(m, g, false);
                    const auto [lo, hi] = extremes(w);
                    const WorkspaceBounds b = workspace_bounds(m, g, 2);
                    CHECK(b.min == lo);
                    CHECK(b.max == hi);
                    CHECK(b.extent() == hi - lo);
                    CHECK(b.count == w.n);
                }
            }
        }
    }
}

TEST_CASE("workspace_voxels: exactly the voxels of the materialised points", "[workspace][voxels]") {
    const std::vector<std::pair<std::array<std::size_t, 4>, double>> cases = {
        {{9, 7, 11, 5}, 0.02}, {{9, 7, 11, 5}, 0.003},   {{21, 21, 21, 1}, 0.01}, {{3, 3, 3, 3}, 1.0},
        {{1, 1, 1, 1}, 0.01},  {{2, 1, 3000, 2}, 0.001}, {{6, 5, 4, 3}, 0.1}};
    for (const auto& [label, m] : test_mechanisms()) {
        for (Sampling by : {Sampling::angle, Sampling::cylinder}) {
            for (const auto& [gg, res] : cases) {
                const WorkspaceGrid g = make_grid(gg[0], gg[1], gg[2], gg[3], by);
                INFO(label << ", by " << name_of(by) << ", grid " << gg[0] << "x" << gg[1] << "x" << gg[2] << "x"
                           << gg[3] << ", resolution " << res);
                const Materialised w = materialise(m, g, false);
                const auto [lo, hi] = extremes(w);
                const WorkspaceVoxels v = workspace_voxels(m, g, res, 2);
                CHECK(v.resolution == res);
                CHECK(v.origin == lo);
                CHECK(v.bounds.min == lo);
                CHECK(v.bounds.max == hi);
                CHECK(v.bounds.count == w.n);
                std::array<std::size_t, 3> shape{};
                for (int d = 0; d < 3; ++d) shape[d] = static_cast<std::size_t>(std::floor((hi[d] - lo[d]) / res)) + 1;
                REQUIRE(v.shape == shape);
                std::vector<std::uint8_t> expected(shape[0] * shape[1] * shape[2], 0);
                for (std::size_t i = 0; i < w.n; ++i) {
                    std::array<std::size_t, 3> idx{};
                    for (int d = 0; d < 3; ++d) {
                        const double c = std::floor((w.points[3 * i + d] - lo[d]) / res);
                        idx[d] = std::min(static_cast<std::size_t>(c), shape[d] - 1);
                    }
                    expected[(idx[0] * shape[1] + idx[1]) * shape[2] + idx[2]] = 1;
                }
                std::size_t mismatches = 0, count = 0;
                for (std::size_t i = 0; i < shape[0]; ++i)
                    for (std::size_t j = 0; j < shape[1]; ++j)
                        for (std::size_t k = 0; k < shape[2]; ++k) {
                            const bool e = expected[(i * shape[1] + j) * shape[2] + k] != 0;
                            mismatches += v.occupied(i, j, k) != e;
                            count += e;
                        }
                CHECK(mismatches == 0);
                CHECK(v.occupied_count() == count);
                CHECK(v.occupied_volume() == Approx(static_cast<double>(count) * res * res * res).epsilon(1e-12));
                CHECK_FALSE(v.occupied(shape[0], 0, 0));
                CHECK_FALSE(v.occupied(0, shape[1], 0));
                CHECK_FALSE(v.occupied(0, 0, shape[2]));
            }
        }
    }
}

TEST_CASE("workspace: bad resolution, too fine a voxel grid, too many streamed samples, bad threads",
          "[workspace][errors]") {
    const Mechanism m = paper_like_parts().make();
    const WorkspaceGrid g = make_grid(3, 3, 3);
    for (double r : {0.0, -0.01, nan_, inf_, -inf_}) {
        ASMKIN_CHECK_THROWS_CONTAINING(workspace_voxels(m, g, r), std::invalid_argument, "resolution");
    }
    CHECK_THROWS_AS(workspace_voxels(m, g, 1e-6), std::length_error);  // WorkspaceTooLarge is a length_error
    const std::size_t s14 = std::size_t{1} << 14;
    for (const WorkspaceGrid& big : {make_grid(10000, 10000, 10000, 2), make_grid(s14, s14, s14, s14)}) {
        ASMKIN_CHECK_THROWS_CONTAINING(workspace_voxels(m, big, 0.01), std::invalid_argument, "samples");
    }
    std::vector<double> p(3 * g.size());
    for (unsigned t : {1025u, 2000u}) {
        ASMKIN_CHECK_THROWS_CONTAINING(workspace_voxels(m, g, 0.05, t), std::invalid_argument, "threads");
    }
    CHECK_NOTHROW(workspace(m, g, p.data(), nullptr, nullptr, 1024));
}

TEST_CASE("workspace: workspace_bytes and check_workspace_memory", "[workspace][memory]") {
    CHECK(workspace_bytes(10, false, false) == std::size_t{10} * 3 * 8);
    CHECK(workspace_bytes(10, true, false) == std::size_t{10} * 7 * 8);
    CHECK(workspace_bytes(10, false, true) == std::size_t{10} * 19 * 8);
    CHECK(workspace_bytes(10, true, true) == std::size_t{10} * 23 * 8);
    CHECK(workspace_bytes(0, true, true) == 0);
    constexpr std::size_t huge = std::numeric_limits<std::size_t>::max();
    CHECK(workspace_bytes(huge / 8, false, false) == huge);  // saturates rather than wraps
    CHECK(workspace_bytes(std::size_t{1} << 60, true, true) == huge);
    CHECK_NOTHROW(check_workspace_memory(4096));
    CHECK_NOTHROW(check_workspace_memory(0));
}

TEST_CASE("workspace: progress fractions and cancellation", "[workspace][progress]") {
    const Mechanism m = paper_like_parts().make();
    auto check_fractions = [](const std::vector<double>& seen) {
        REQUIRE_FALSE(seen.empty());
        for (std::size_t i = 0; i < seen.size(); ++i) {
            CHECK(seen[i] >= 0.0);
            CHECK(seen[i] <= 1.0);
            if (i > 0) CHECK(seen[i] >= seen[i - 1]);
        }
        CHECK(seen.back() == 1.0);
    };
    const WorkspaceGrid g = make_grid(30, 20, 40, 6);
    std::vector<double> seen;
    const Progress record = [&](double f) {
        seen.push_back(f);
        return true;
    };
    std::vector<double> p(3 * g.size());
    workspace(m, g, p.data(), nullptr, nullptr, 0, record);
    check_fractions(seen);
    seen.clear();
    workspace_bounds(m, g, 0, record);
    check_fractions(seen);
    seen.clear();
    workspace_voxels(m, make_grid(600, 300, 3, 40), 0.05, 0, record);  // long enough for reports on the way
    check_fractions(seen);

    // A long streamed call (4e8 samples) stops soon after a report answers false.
    const WorkspaceGrid long_grid = make_grid(2000, 2000, 2, 50);
    std::size_t calls = 0;
    const Progress stop = [&](double) {
        ++calls;
        return false;
    };
    CHECK_THROWS_AS(workspace_bounds(m, long_grid, 0, stop), WorkspaceCancelled);
    CHECK(calls >= 1);
    CHECK_THROWS_AS(workspace_voxels(m, long_grid, 0.05, 0, stop), WorkspaceCancelled);
}

TEST_CASE("workspace: progress answering false cancels even a short call", "[workspace][progress]") {
    // "return false to cancel (the call then throws WorkspaceCancelled)", whatever the grid's size.
    const Mechanism m = paper_like_parts().make();
    const WorkspaceGrid g = make_grid(5, 5, 5, 2);
    const Progress stop = [](double) { return false; };
    CHECK_THROWS_AS(workspace_bounds(m, g, 0, stop), WorkspaceCancelled);
    CHECK_THROWS_AS(workspace_voxels(m, g, 0.05, 0, stop), WorkspaceCancelled);
}

TEST_CASE("workspace: Fig. 11 — symmetric about y = 0", "[workspace][paper]") {
    // Mirroring in y = 0 maps (θr, φ, ψ, θf) to (θr, −φ, −ψ, θf): node (ir, is, ip, f) to
    // (ir, ns−1−is, np−1−ip, f).
    Parts parts = paper_like_parts();
    parts.roll = {-0.5, 0.5};
    const Mechanism m = parts.make();
    for (Sampling by : {Sampling::angle, Sampling::cylinder}) {
        for (const auto& gg : std::vector<std::array<std::size_t, 4>>{{9, 5, 7, 5}, {8, 4, 6, 4}, {7, 3, 5, 1}}) {
            INFO("by " << name_of(by) << ", grid " << gg[0] << "x" << gg[1] << "x" << gg[2] << "x" << gg[3]);
            const std::size_t ns = gg[0], nr = gg[1], nf = gg[2], np = gg[3];
            const Materialised w = materialise(m, make_grid(ns, nr, nf, np, by), false);
            double worst = 0.0;
            for (std::size_t ir = 0; ir < nr; ++ir)
                for (std::size_t is = 0; is < ns; ++is)
                    for (std::size_t ip = 0; ip < np; ++ip)
                        for (std::size_t f = 0; f < nf; ++f) {
                            const std::size_t i = ((ir * ns + is) * np + ip) * nf + f;
                            const std::size_t j = ((ir * ns + (ns - 1 - is)) * np + (np - 1 - ip)) * nf + f;
                            const Eigen::Vector3d a = w.point(i), b = w.point(j);
                            worst = std::max(
                                {worst, std::abs(a.x() - b.x()), std::abs(a.y() + b.y()), std::abs(a.z() - b.z())});
                        }
            CHECK(worst <= 1e-12);
            const WorkspaceBounds bounds = workspace_bounds(m, make_grid(ns, nr, nf, np, by));
            CHECK(close_abs(bounds.max.y(), -bounds.min.y(), 1e-12));
        }
    }
}

TEST_CASE("workspace: Fig. 11 — the depression angle exceeds the elevation angle", "[workspace][paper]") {
    for (const auto& [label, m] : test_mechanisms()) {
        for (Sampling by : {Sampling::angle, Sampling::cylinder}) {
            INFO(label << ", by " << name_of(by));
            const Materialised w = materialise(m, make_grid(11, 21, 21, 5, by), false);
            const double x0 = m.chain().l1;  // the rear pitch axis
            double depression = -inf_, elevation = -inf_;
            for (std::size_t i = 0; i < w.n; ++i) {
                const Eigen::Vector3d p = w.point(i);
                depression = std::max(depression, std::atan2(-p.z(), p.x() - x0));
                elevation = std::max(elevation, std::atan2(p.z(), p.x() - x0));
            }
            CHECK(depression > elevation);
            CHECK(elevation > 0.0);
        }
    }
}

// Fuzz finding (docs/reliability.md): with one sample, a subnormal resolution passes the size check (every
// extent is 0, one voxel), but 1/resolution = inf made the offset 0·inf = NaN, cast to an integer
// (undefined behaviour, reported by UBSan).
TEST_CASE("workspace_voxels: one voxel at a subnormal resolution (fuzz)", "[workspace][voxels]") {
    const Mechanism m = paper_like_parts().make();
    for (const double r : {1.005039290205632e-314, 5e-324, 1e-300}) {
        CAPTURE(r);
        const WorkspaceVoxels v = workspace_voxels(m, make_grid(1, 1, 1), r);
        CHECK(v.shape == std::array<std::size_t, 3>{1, 1, 1});
        CHECK(v.occupied(0, 0, 0));
        CHECK(v.occupied_count() == 1);
        CHECK(v.occupied_volume() == 0.0);  // r³ underflows
    }
}

// Fuzz finding: occupied_count · resolution³ past the largest double is +inf, as the header now says.
TEST_CASE("workspace_voxels: occupied_volume is +inf once resolution^3 overflows (fuzz)", "[workspace][voxels]") {
    const Mechanism m = paper_like_parts().make();
    const WorkspaceGrid g = make_grid(3, 3, 3);
    CHECK(workspace_voxels(m, g, 7.2079568682572e+280).occupied_volume() == inf_);
    CHECK(workspace_voxels(m, g, 1e300).occupied_volume() == inf_);
    const WorkspaceVoxels v = workspace_voxels(m, g, 1e100);  // one voxel of (1e100 m)³
    CHECK(v.occupied_count() == 1);
    CHECK(close_rel(v.occupied_volume(), 1e300, 1e-15));
}
