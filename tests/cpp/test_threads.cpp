// Concurrent use of one shared const Mechanism from several std::threads: every entry point gives, bit for
// bit, what the same call gives alone. (The thread count inside one call is covered by test_vector_trig.cpp
// for the batch kernels, test_workspace.cpp for the workspace and test_tolerance.cpp for the Monte Carlo.)

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "asmkin/batch.hpp"
#include "asmkin/detail/batch_kernels.hpp"
#include "asmkin/inverse_kinematics.hpp"
#include "asmkin/tolerance.hpp"
#include "asmkin/transmission.hpp"
#include "asmkin/vehicle.hpp"
#include "asmkin/workspace.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

// Every number a job produced, in order: two runs agree when their bytes do (NaN included).
using Bits = std::vector<double>;

void append(Bits& out, const double* p, std::size_t n) { out.insert(out.end(), p, p + n); }
void append(Bits& out, const std::vector<double>& v) { append(out, v.data(), v.size()); }

bool same_bits(const Bits& a, const Bits& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The batch kernels, from the public entry points and from detail:: with a thread count of the job's own.
Bits kernels(const Mechanism& m, unsigned seed) {
    const std::size_t n = 2 * detail::batch_min_per_thread + std::size_t{64} * (seed % 3) + seed;  // ragged, threadable
    const JointRanges& r = m.joint_ranges();
    Random rng(seed);
    std::vector<double> tr(n), phi(n), psi(n), tf(n), pose(6 * n), pts(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        tr[i] = rng.uniform(r.rear_pitch.lo, r.rear_pitch.hi);
        phi[i] = rng.uniform(r.steer.lo, r.steer.hi);
        psi[i] = rng.uniform(m.roll_limits().lo, m.roll_limits().hi);
        tf[i] = rng.uniform(r.front_pitch.lo, r.front_pitch.hi);
        for (int k = 0; k < 6; ++k) pose[6 * i + k] = rng.uniform(-2, 2);
        for (int k = 0; k < 3; ++k) pts[3 * i + k] = rng.uniform(-1, 1);
    }
    const JointArrays q{tr.data(), phi.data(), psi.data(), tf.data()};
    std::vector<double> T(16 * n), F(std::size_t{80} * 256), W(3 * n), O(3 * n), right(n), left(n), rear(n), front(n),
        back(n), steer(n);
    forward_batch(m, q, pose.data(), n, T.data());
    frames_batch(m, q, pose.data(), 256, F.data());
    detail::points_batch(m, q, pts.data(), pose.data(), n, W.data(), Limits::raise, 1 + seed % 3);
    detail::points_batch(m, q, nullptr, nullptr, n, O.data(), Limits::raise, 1 + seed % 2);
    cylinder_lengths_batch(m, tr.data(), phi.data(), tf.data(), n, right.data(), left.data(), rear.data(),
                           front.data());
    joint_angle_batch(m, Cylinder::front_pitch, front.data(), n, back.data());
    steer_angle_batch(m, right.data(), left.data(), n, steer.data());
    Bits out;
    for (const auto* v : {&T, &F, &W, &O, &right, &left, &rear, &front, &back, &steer}) append(out, *v);
    return out;
}

Bits grids(const Mechanism& m, unsigned seed) {
    WorkspaceGrid g;
    g.n_steer = 9 + seed % 4;
    g.n_rear = 7;
    g.n_front = 11;
    g.n_roll = 3;
    g.by = seed % 2 ? Sampling::angle : Sampling::cylinder;
    std::vector<double> points(3 * g.size()), joints(4 * g.size());
    workspace(m, g, points.data(), joints.data(), nullptr, 1 + seed % 2);
    const WorkspaceBounds b = workspace_bounds(m, g, 1 + seed % 3);
    const WorkspaceVoxels v = workspace_voxels(m, g, 0.03, 2);
    Bits out;
    append(out, points);
    append(out, joints);
    append(out, b.min.data(), 3);
    append(out, b.max.data(), 3);
    out.push_back(static_cast<double>(b.count));
    out.push_back(static_cast<double>(v.occupied_count()));
    for (std::uint64_t word : v.bits) {
        out.push_back(static_cast<double>(word >> 32));  // each half exactly representable
        out.push_back(static_cast<double>(word & 0xffffffffu));
    }
    return out;
}

Bits design_and_ik(const Mechanism& m, unsigned seed) {
    PinTolerances tol{};
    for (DimensionTolerance& t : tol) t = {2e-4, seed % 2 ? Distribution::normal : Distribution::uniform};
    const MonteCarloRanges mc = monte_carlo_ranges(m, tol, 300, seed, 1 + seed % 2);
    Bits out;
    append(out, mc.dimensions);
    for (const RangeSamples* s : {&mc.steer, &mc.rear_pitch, &mc.front_pitch}) {
        append(out, s->lo);
        append(out, s->hi);
    }
    const RangeSensitivity rs = range_sensitivity(m);
    for (const auto& joint : rs.values)
        for (const PinDimensions& end : joint) append(out, end.data(), end.size());
    Random rng(seed);
    for (int k = 0; k < 4; ++k) {
        const IKSolution o = orientation_ik(
            m, orientation_from_ypr(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)),
            OrientationIKOptions{});
        out.insert(out.end(), {o.joints.theta_r, o.joints.phi, o.joints.psi, o.joints.theta_f, o.residual});
    }
    const JointRanges& r = m.joint_ranges();
    const JointAngles q{0.5 * r.rear_pitch.hi, 0.3 * r.steer.lo, 0.1, 0.4 * r.front_pitch.hi};
    const IKSolution p = position_ik(m, m.front_center(q));
    out.insert(out.end(), {p.joints.theta_r, p.joints.phi, p.joints.psi, p.joints.theta_f, p.residual});
    const double phi = r.steer.hi * (0.1 + 0.1 * (seed % 8));
    const TurningRadius t = turning_radius(m, phi);
    out.insert(out.end(), {t.rear, t.front, joint_torque(m, Cylinder::rear_pitch, 0.5 * r.rear_pitch.hi, 1e4),
                           cylinder_speed(m, Cylinder::steer_left, phi, 0.2)});
    return out;
}

using Job = Bits (*)(const Mechanism&, unsigned);

}  // namespace

TEST_CASE("threads: concurrent calls on one shared Mechanism give the bits of serial calls", "[threads]") {
    const Mechanism m = Mechanism::reference();
    const Job jobs[] = {kernels, grids, design_and_ik};
    constexpr unsigned seeds = 4;
    std::vector<Bits> expected;
    for (Job job : jobs)
        for (unsigned s = 0; s < seeds; ++s) expected.push_back(job(m, s));

    // Eight threads take the (job, seed) tasks from a shared counter, each task twice, in an order that
    // mixes the jobs; any mismatch or exception is recorded and reported from this thread.
    const std::size_t tasks = 2 * expected.size();
    std::atomic<std::size_t> next{0};
    std::vector<int> mismatches(expected.size(), 0);
    std::mutex lock;
    std::vector<std::string> errors;
    auto worker = [&] {
        for (std::size_t k; (k = next.fetch_add(1)) < tasks;) {
            const std::size_t task = (k * 7) % expected.size();
            try {
                const Bits got = jobs[task / seeds](m, static_cast<unsigned>(task % seeds));
                if (!same_bits(got, expected[task])) {
                    const std::lock_guard<std::mutex> guard(lock);
                    ++mismatches[task];
                }
            } catch (const std::exception& e) {
                const std::lock_guard<std::mutex> guard(lock);
                errors.emplace_back(e.what());
            }
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(8);
    for (int i = 0; i < 8; ++i) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();

    for (const std::string& e : errors) FAIL_CHECK("exception in a worker: " << e);
    for (std::size_t task = 0; task < expected.size(); ++task) {
        INFO("job " << task / seeds << ", seed " << task % seeds);
        CHECK(mismatches[task] == 0);
    }
    CHECK(m == Mechanism::reference());
}
