// libFuzzer target: arbitrary doubles (every bit pattern: NaN, ±inf, subnormals, huge) for the geometry,
// the angles and the lengths, through the C++ entry points (docs/reliability.md).
//
// Input: one flag byte, then the geometry, then operations until the input runs out. Flag bit 0 set: the
// reference design; clear: 23 doubles of geometry (chain 4, steer 4, rear pitch 5, front pitch 3,
// cylinder 2 + 2 diameters used if flag bit 1 is set, roll limits 2). Each operation is one byte (bits
// 0–6: its index modulo 16, see op(); bit 7: Limits::ignore) followed by the doubles it reads; a read
// past the end gives 0. At most 16 operations run per input.
//
// Passes when every call either returns finite results (NaN and inf only where the header documents
// them) that keep the documented invariants, or throws one of the documented types (docs/errors.md):
// std::invalid_argument, std::domain_error (UnreachableError), std::overflow_error, WorkspaceTooLarge
// and ModeError. Anything else, or a broken invariant, traps.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "asmkin/articulation.hpp"
#include "asmkin/batch.hpp"
#include "asmkin/chain.hpp"
#include "asmkin/detail/batch_kernels.hpp"
#include "asmkin/inverse_kinematics.hpp"
#include "asmkin/joint_range.hpp"
#include "asmkin/mechanism.hpp"
#include "asmkin/paper.hpp"
#include "asmkin/tolerance.hpp"
#include "asmkin/transmission.hpp"
#include "asmkin/vehicle.hpp"
#include "asmkin/workspace.hpp"

using namespace asmkin;

namespace {

// A failed check: say which, then trap so that libFuzzer keeps the input.
[[noreturn]] void fail(const char* what, int line) {
    std::fprintf(stderr, "fuzz_mechanism: line %d: %s\n", line, what);
    __builtin_trap();
}
#define REQUIRE(cond)                       \
    do {                                    \
        if (!(cond)) fail(#cond, __LINE__); \
    } while (0)

// ASMKIN_FUZZ_TRACE set: every operation and every double read is printed, to triage a finding.
const bool trace = std::getenv("ASMKIN_FUZZ_TRACE") != nullptr;

class Input {
public:
    Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    bool empty() const { return pos_ >= size_; }
    std::uint8_t byte() {
        const std::uint8_t b = pos_ < size_ ? data_[pos_++] : 0;
        if (trace) std::fprintf(stderr, "  byte %u\n", b);
        return b;
    }
    // The next 8 bytes as a double, bit for bit; missing bytes are 0.
    double real() {
        std::uint64_t bits = 0;
        const std::size_t k = std::min<std::size_t>(8, size_ - std::min(pos_, size_));
        std::memcpy(&bits, data_ + pos_, k);
        pos_ += 8;
        double x;
        std::memcpy(&x, &bits, sizeof(x));
        if (trace) std::fprintf(stderr, "  %.17g\n", x);
        return x;
    }
    std::optional<double> maybe_real() {
        const bool given = byte() & 1;
        const double x = real();
        return given ? std::optional<double>(x) : std::nullopt;
    }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

// Runs f: true if it returns, false if it throws one of the documented types (which ends one operation, or
// one motion; the next runs on); anything else traps.
template <class F>
bool completes(F f) {
    try {
        f();
        return true;
    } catch (const std::invalid_argument&) {
    } catch (const std::domain_error&) {
    } catch (const std::overflow_error&) {
    } catch (const WorkspaceTooLarge&) {
    } catch (const ModeError&) {
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz_mechanism: undocumented exception: %s\n", e.what());
        __builtin_trap();
    } catch (...) {
        std::fprintf(stderr, "fuzz_mechanism: an exception not derived from std::exception\n");
        __builtin_trap();
    }
    return false;
}

bool finite(double x) { return std::isfinite(x); }
template <class Derived>
bool finite(const Eigen::DenseBase<Derived>& m) {
    return m.allFinite();
}
bool finite(const CylinderLengths& l) {
    return finite(l.steer_right) && finite(l.steer_left) && finite(l.rear_pitch) && finite(l.front_pitch);
}
bool finite(const JointAngles& q) { return finite(q.theta_r) && finite(q.phi) && finite(q.psi) && finite(q.theta_f); }

// Every angle the call draws comes from the input; one bit of the operation byte says whether limits
// are enforced.
JointAngles angles(Input& in) {
    JointAngles q;
    q.theta_r = in.real();
    q.phi = in.real();
    q.psi = in.real();
    q.theta_f = in.real();
    return q;
}
RearPose pose(Input& in) { return {in.real(), in.real(), in.real(), in.real(), in.real(), in.real()}; }
Cylinder cylinder(Input& in) { return static_cast<Cylinder>(in.byte() % 4); }
Joint joint(Input& in) { return static_cast<Joint>(in.byte() % 4); }

// Size of the chain's terms, for tolerances relative to the geometry.
double chain_scale(const Mechanism& m) {
    const ChainLengths& c = m.chain();
    return c.l1 + c.l2 + c.l3 + c.l4;
}

void check_ranges(const Mechanism& m) {
    for (const JointRange* r : {&m.joint_ranges().steer, &m.joint_ranges().rear_pitch, &m.joint_ranges().front_pitch}) {
        REQUIRE(finite(r->lo) && finite(r->hi));
        REQUIRE(r->lo < 0.0 && 0.0 < r->hi);
    }
}

// The joint range of the joint a cylinder drives.
const JointRange& range_of(const Mechanism& m, Cylinder c) {
    switch (c) {
        case Cylinder::rear_pitch: return m.joint_ranges().rear_pitch;
        case Cylinder::front_pitch: return m.joint_ranges().front_pitch;
        default: return m.joint_ranges().steer;
    }
}

void op_chain(const Mechanism& m, Input& in, Limits check) {
    const JointAngles q = angles(in);
    const RearPose p = pose(in);
    const Eigen::Vector3d p5(in.real(), in.real(), in.real());
    const auto F = m.frames(q, p, check);
    for (const auto& T : F) REQUIRE(finite(T));
    const Eigen::Matrix4d T = m.forward(q, p, check);
    REQUIRE(finite(T));
    const Eigen::Vector3d o5 = m.front_center(q, check);
    REQUIRE(finite(o5));
    const Eigen::Vector3d r = m.point_in_rear(q, p5, check);
    REQUIRE(finite(r));
    const Eigen::Vector3d w = m.point_in_world(q, p5, p, check);
    REQUIRE(finite(w));
    // The closed form of point_in_rear against the product of eqs. (2)–(5) (with the zero pose ⁰T₅ = ¹T₅),
    // and point_in_world against ⁰T₅ p.
    const Eigen::Matrix4d T15 = m.forward(q, RearPose{}, check);
    const Eigen::Vector3d r2 = T15.topLeftCorner<3, 3>() * p5 + T15.topRightCorner<3, 1>();
    const Eigen::Vector3d w2 = T.topLeftCorner<3, 3>() * p5 + T.topRightCorner<3, 1>();
    const double scale = chain_scale(m) + p5.cwiseAbs().sum();
    REQUIRE((r - r2).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    REQUIRE((w - w2).cwiseAbs().maxCoeff() <= 1e-9 * (scale + std::abs(p.x1) + std::abs(p.y1) + std::abs(p.z1)));
}

void op_lengths(const Mechanism& m, Input& in, Limits check) {
    const double theta_r = in.real(), phi = in.real(), theta_f = in.real();
    const CylinderLengths l = m.cylinder_lengths(theta_r, phi, theta_f, check);
    REQUIRE(finite(l));
    // Inside the ranges every length lies within the stroke, and the inverse returns to the angle's length.
    if (check == Limits::raise) {
        const CylinderSpec& s = m.cylinder();
        const double tol = 1e-9 * s.max_length();
        for (double v : {l.steer_right, l.steer_left, l.rear_pitch, l.front_pitch}) {
            REQUIRE(v >= s.min_length() - tol && v <= s.max_length() + tol);
        }
        const double back = m.joint_angle(Cylinder::rear_pitch, l.rear_pitch);
        REQUIRE(std::abs(m.linkage(Cylinder::rear_pitch).length(back) - l.rear_pitch) <= tol);
    }
}

void op_joint_angle(const Mechanism& m, Input& in) {
    const Cylinder c = cylinder(in);
    const double length = in.real();
    const Limits policy = in.byte() & 1 ? Limits::nan : Limits::raise;
    const double angle = m.joint_angle(c, length, policy);
    if (policy == Limits::nan && std::isnan(angle)) return;  // documented: NaN out of range
    REQUIRE(finite(angle));
    const JointRange& r = range_of(m, c);
    REQUIRE(angle >= r.lo && angle <= r.hi);
    // l(θ(l)) = l: the inverse is backward stable even near a dead centre, where dl/dθ → 0.
    const double tol = 1e-9 * m.cylinder().max_length();
    const double l = std::clamp(length, m.cylinder().min_length(), m.cylinder().max_length());
    REQUIRE(std::abs(m.linkage(c).length(angle) - l) <= tol);
}

void op_linkage(const Mechanism& m, Input& in) {
    const CylinderLinkage& L = m.linkage(cylinder(in));
    const double theta = in.real();
    REQUIRE(finite(L.length(theta)) && finite(L.length_squared(theta)) && finite(L.moment_arm(theta)));
    const double length = in.real();
    const double a = L.angle(length);
    REQUIRE(finite(a));
    const AngleInterval b = L.branch();
    REQUIRE(a >= b.lo - 1e-12 && a <= b.hi + 1e-12);
}

// The batch kernels against the scalar calls they batch, for n up to 70 (two blocks of 64).
void op_batch(const Mechanism& m, Input& in, Limits check) {
    const std::size_t n = 1 + in.byte() % 70;
    const unsigned threads = 1 + in.byte() % 2;
    const bool with_pose = in.byte() & 1;
    std::vector<double> tr(n), ph(n), ps(n), tf(n), rp, p5(3 * n);
    // A few doubles from the input, repeated over the batch, so that short inputs still fill it.
    const JointAngles q0 = angles(in);
    const JointAngles dq = angles(in);
    for (std::size_t i = 0; i < n; ++i) {
        const auto k = static_cast<double>(i % 5);
        tr[i] = q0.theta_r + k * dq.theta_r;
        ph[i] = q0.phi + k * dq.phi;
        ps[i] = q0.psi + k * dq.psi;
        tf[i] = q0.theta_f + k * dq.theta_f;
    }
    const RearPose p = pose(in);
    if (with_pose) {
        for (std::size_t i = 0; i < n; ++i) rp.insert(rp.end(), {p.x1, p.y1, p.z1, p.psi1, p.theta1, p.phi1});
    }
    const Eigen::Vector3d point(in.real(), in.real(), in.real());
    for (std::size_t i = 0; i < n; ++i) std::copy(point.data(), point.data() + 3, p5.data() + 3 * i);
    const JointArrays q{tr.data(), ph.data(), ps.data(), tf.data()};
    const double* pose_ptr = with_pose ? rp.data() : nullptr;

    std::vector<double> T(16 * n), frames(80 * n), pts(3 * n), sr(n), sl(n), rpl(n), fp(n);
    detail::forward_batch(m, q, pose_ptr, n, T.data(), check, threads);
    frames_batch(m, q, pose_ptr, n, frames.data(), check);
    detail::points_batch(m, q, p5.data(), pose_ptr, n, pts.data(), check, threads);
    cylinder_lengths_batch(m, tr.data(), ph.data(), tf.data(), n, sr.data(), sl.data(), rpl.data(), fp.data(), check);
    const double scale =
        chain_scale(m) + point.cwiseAbs().sum() + (with_pose ? std::abs(p.x1) + std::abs(p.y1) + std::abs(p.z1) : 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const JointAngles qi{tr[i], ph[i], ps[i], tf[i]};
        const RearPose pi = with_pose ? p : RearPose{};
        const Eigen::Matrix4d Ts = m.forward(qi, pi, check);
        const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> Tb(T.data() + 16 * i);
        REQUIRE(finite(Tb));
        REQUIRE((Tb - Ts).cwiseAbs().maxCoeff() <= 1e-9 * scale);
        const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> F5(frames.data() + 80 * i + 64);
        REQUIRE((F5 - Ts).cwiseAbs().maxCoeff() <= 1e-9 * scale);
        const Eigen::Vector3d ps_i =
            with_pose ? m.point_in_world(qi, point, pi, check) : m.point_in_rear(qi, point, check);
        const Eigen::Map<const Eigen::Vector3d> pb(pts.data() + 3 * i);
        REQUIRE(finite(pb));
        REQUIRE((pb - ps_i).cwiseAbs().maxCoeff() <= 1e-9 * scale);
        REQUIRE(finite(sr[i]) && finite(sl[i]) && finite(rpl[i]) && finite(fp[i]));
    }

    // Lengths back to angles, one policy for the batch.
    const Limits policy = in.byte() & 1 ? Limits::nan : Limits::raise;
    std::vector<double> phi(n), back(n);
    joint_angle_batch(m, Cylinder::front_pitch, fp.data(), n, back.data(), policy, "front_pitch");
    steer_angle_batch(m, sr.data(), sl.data(), n, phi.data(), policy);
    for (std::size_t i = 0; i < n; ++i) {
        if (policy == Limits::nan && (std::isnan(back[i]) || std::isnan(phi[i]))) continue;
        REQUIRE(finite(back[i]) && finite(phi[i]));
    }
}

void op_workspace(const Mechanism& m, Input& in) {
    WorkspaceGrid g;
    g.n_rear = in.byte() % 4;
    g.n_steer = in.byte() % 4;
    g.n_front = in.byte() % 4;
    g.n_roll = in.byte() % 3;
    const std::uint8_t flags = in.byte();
    g.by = flags & 1 ? Sampling::angle : Sampling::cylinder;
    if (flags & 2) g.roll = std::array<double, 2>{in.real(), in.real()};
    const unsigned threads = 1 + (flags >> 2) % 2;
    const WorkspaceBounds b = workspace_bounds(m, g, threads);
    REQUIRE(finite(b.min) && finite(b.max));
    REQUIRE(b.count == g.size());
    std::vector<double> points(3 * b.count), joints(4 * b.count);
    workspace(m, g, points.data(), joints.data(), nullptr, threads);
    for (std::size_t i = 0; i < b.count; ++i) {
        const Eigen::Map<const Eigen::Vector3d> p(points.data() + 3 * i);
        REQUIRE(finite(p));
        REQUIRE((p.array() >= b.min.array()).all() && (p.array() <= b.max.array()).all());
        const JointAngles q{joints[4 * i], joints[4 * i + 1], joints[4 * i + 2], joints[4 * i + 3]};
        REQUIRE(m.within_limits(q));
    }
    if (flags & 8) {
        const double resolution = in.real();
        const WorkspaceVoxels v = workspace_voxels(m, g, resolution, threads);
        REQUIRE(v.occupied_count() >= 1 && v.occupied_count() <= b.count);
        // Documented: +inf where occupied_count · resolution³ exceeds the largest double.
        REQUIRE(finite(v.occupied_volume()) || (resolution > 5e102 && v.occupied_volume() > 0));
    }
}

void op_articulation(const Mechanism& m, Input& in) {
    Articulation a(m, static_cast<Mode>(in.byte() % 3));
    const int steps = 1 + in.byte() % 4;
    for (int k = 0; k < steps; ++k) {
        const std::uint8_t what = in.byte();
        a.set_mode(static_cast<Mode>(what % 3));
        completes([&] {
            MotionResult r;
            if (what & 4) {
                Command c;
                c.theta_r = in.maybe_real();
                c.phi = in.maybe_real();
                c.theta_f = in.maybe_real();
                c.rear_pitch = in.maybe_real();
                c.steer_right = in.maybe_real();
                c.steer_left = in.maybe_real();
                c.front_pitch = in.maybe_real();
                r = a.command(c);
            } else {
                ImposedMotion im;
                im.theta_r = in.maybe_real();
                im.phi = in.maybe_real();
                im.psi = in.maybe_real();
                im.theta_f = in.maybe_real();
                r = a.impose(im);
            }
            REQUIRE(finite(r.joints) && finite(r.cylinder_lengths));
            REQUIRE(m.within_limits(r.joints));
            if (r.oil_volumes) REQUIRE(finite(r.oil_volumes->total().net()));
        });
        // A refused motion leaves the state as it was, inside the limits.
        REQUIRE(m.within_limits(a.joints()));
    }
}

void op_transmission(const Mechanism& m, Input& in, Limits check) {
    const Cylinder c = cylinder(in);
    const double angle = in.real(), x = in.real(), y = in.real();
    switch (in.byte() % 7) {
        case 0: REQUIRE(finite(cylinder_speed(m, c, angle, x, check))); break;
        case 1: REQUIRE(finite(joint_rate(m, c, angle, x, check))); break;
        case 2: REQUIRE(finite(joint_torque(m, c, angle, x, check))); break;
        case 3: REQUIRE(finite(steer_torque(m, angle, x, y, check))); break;
        case 4: REQUIRE(finite(pressure_torque(m, joint(in), angle, x, in.byte() % 3 - 1, check))); break;
        case 5: {
            const OilVolume v = displaced_volume(m.cylinder(), x);
            REQUIRE(finite(v.cap) && finite(v.rod));
            break;
        }
        default: REQUIRE(finite(cylinder_force(m.cylinder(), x, y))); break;
    }
}

void op_ik(const Mechanism& m, Input& in) {
    const std::uint8_t flags = in.byte();
    IKSolution s;
    try {
        if (flags & 1) {
            PositionIKOptions o;
            o.on_unreachable = flags & 2 ? Unreachable::nearest : Unreachable::raise;
            o.tolerance = flags & 4 ? in.real() : 1e-9;
            s = position_ik(m, Eigen::Vector3d(in.real(), in.real(), in.real()), o);
        } else {
            OrientationIKOptions o;
            o.policy = static_cast<PitchPolicy>((flags >> 3) % 5);
            o.theta_r = in.real();
            o.on_unreachable = flags & 2 ? Unreachable::nearest : Unreachable::raise;
            o.tolerance = flags & 4 ? in.real() : 1e-9;
            Eigen::Matrix3d R;
            if (flags & 128) {
                for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = in.real();
            } else {
                R = orientation_from_ypr(in.real(), in.real(), in.real());
            }
            s = orientation_ik(m, R, o);
        }
    } catch (const UnreachableError& e) {
        s = e.nearest();
    }
    REQUIRE(finite(s.joints) && finite(s.lengths) && finite(s.stroke_margin) && finite(s.residual));
    REQUIRE(m.within_limits(s.joints));
    REQUIRE(s.residual >= 0.0);
}

void op_vehicle(const Mechanism& m, Input& in, Limits check) {
    switch (in.byte() % 4) {
        case 0: {
            const double phi = in.real();
            const TurningRadius r = turning_radius(m, phi, check);
            if (phi == 0.0) {
                REQUIRE(r.rear == std::numeric_limits<double>::infinity() && r.front == r.rear);
            } else if (std::abs(phi) < chain_scale(m) / std::numeric_limits<double>::max()) {
                // Documented: a radius beyond the largest double is ±inf with the sign of φ.
                for (double x : {r.rear, r.front}) REQUIRE(!std::isnan(x) && (x > 0) == (phi > 0));
            } else {
                REQUIRE(finite(r.rear) && finite(r.front));
            }
            break;
        }
        case 1: {
            const MinTurningRadius r = min_turning_radius(m);
            REQUIRE(finite(r.left.rear) && finite(r.left.front) && finite(r.right.rear) && finite(r.right.front));
            break;
        }
        case 2: {
            const int n = 2 + in.byte() % 4;
            Eigen::VectorXd t(n), phi(n), speed(in.byte() & 1 ? n : 1);
            for (int i = 0; i < n; ++i) t[i] = in.real();
            for (int i = 0; i < n; ++i) phi[i] = in.real();
            for (Eigen::Index i = 0; i < speed.size(); ++i) speed[i] = in.real();
            const PlanarPose start{in.real(), in.real(), in.real()};
            const VehiclePath p = articulated_path(m, t, phi, speed, start, 1 + in.byte() % 8, check);
            REQUIRE(finite(p.rear) && finite(p.front) && finite(p.phi));
            // offtracking is NaN where O1 has no foot on the front path (documented), else finite.
            for (Eigen::Index i = 0; i < p.offtracking.size(); ++i) REQUIRE(!std::isinf(p.offtracking[i]));
            break;
        }
        default: {
            const int samples = in.byte() % 12;
            const Eigen::Vector3d nose(in.real(), in.real(), in.real());
            const NoseRise r = nose_rise(m, samples, nose, in.real(), in.real(), in.real());
            REQUIRE(finite(r.front_pitch) && finite(r.theta_f) && finite(r.nose) && finite(r.dz_dl));
            break;
        }
    }
}

// The free functions of transforms.hpp and chain.hpp, on link lengths from the input (not a Mechanism's).
void op_free_chain(Input& in) {
    const ChainLengths L{in.real(), in.real(), in.real(), in.real()};
    const JointAngles q = angles(in);
    const RearPose p = pose(in);
    const Eigen::Vector3d p5(in.real(), in.real(), in.real());
    switch (in.byte() % 5) {
        case 0: REQUIRE(finite(rot(static_cast<Axis>(in.byte() % 3), q.phi))); break;
        case 1: REQUIRE(finite(trans(p.x1, p.y1, p.z1))); break;
        case 2: REQUIRE(finite(T_0_1(p))); break;
        case 3:
            REQUIRE(finite(T_1_2(L.l1, q.theta_r)) && finite(T_2_3(L.l2, q.phi)) && finite(T_3_4(L.l3, q.psi)) &&
                    finite(T_4_5(L.l4, q.theta_f)));
            break;
        default: {
            for (const auto& T : frames(L, q, p)) REQUIRE(finite(T));
            const Eigen::Matrix4d T = forward(L, q, p);
            REQUIRE(finite(T));
            REQUIRE(finite(front_center(L, q)));
            const Eigen::Vector3d r = point_in_rear(L, q, p5);
            const Eigen::Vector3d w = point_in_world(L, q, p5, p);
            REQUIRE(finite(r) && finite(w));
            // The closed form of point_in_rear against ¹T₅ p from the product of eqs. (2)–(5).
            const Eigen::Matrix4d T15 = forward(L, q, RearPose{});
            const Eigen::Vector3d r2 = T15.topLeftCorner<3, 3>() * p5 + T15.topRightCorner<3, 1>();
            const double scale = L.l1 + L.l2 + L.l3 + L.l4 + p5.cwiseAbs().sum();
            REQUIRE((r - r2).cwiseAbs().maxCoeff() <= 1e-9 * scale);
            break;
        }
    }
}

// CylinderLinkage from arbitrary coefficients or pins, and joint_range on it.
void op_raw_linkage(const Mechanism& m, Input& in) {
    const std::uint8_t flags = in.byte();
    const double a = in.real(), b = in.real(), c = in.real();
    const CylinderLinkage L = flags & 1 ? CylinderLinkage::from_pins({a, b}, {c, in.real()}) : CylinderLinkage(a, b, c);
    REQUIRE(finite(L.min_length()) && finite(L.max_length()) && finite(L.neutral_length()));
    REQUIRE(L.min_length() <= L.neutral_length() && L.neutral_length() <= L.max_length());
    const AngleInterval br = L.branch();
    REQUIRE(finite(br.lo) && finite(br.hi) && br.lo < 0.0 && 0.0 < br.hi);
    const double theta = in.real();
    REQUIRE(finite(L.length(theta)) && finite(L.length_squared(theta)));
    try {
        REQUIRE(finite(L.moment_arm(theta)));
    } catch (const std::domain_error&) {  // documented: the pins coincide there (length 0)
    }
    const double length = in.real();
    const double angle = L.angle(length);
    REQUIRE(finite(angle) && angle >= br.lo - 1e-12 && angle <= br.hi + 1e-12);
    if (flags & 2) {
        const CylinderSpec spec = flags & 4 ? m.cylinder() : CylinderSpec{in.real(), in.real()};
        const JointRange r = joint_range({{Cylinder::front_pitch, L}}, spec);
        REQUIRE(finite(r.lo) && finite(r.hi) && r.lo < 0.0 && 0.0 < r.hi);
        REQUIRE(r.lo >= br.lo - 1e-12 && r.hi <= br.hi + 1e-12);
    }
}

// The printed and corrected equations of paper.hpp, on the Mechanism's geometry or on one from the input.
void op_paper(const Mechanism& m, Input& in) {
    const std::uint8_t flags = in.byte();
    SteerGeometry s = m.steer();
    RearPitchGeometry r = m.rear_pitch();
    FrontPitchGeometry f = m.front_pitch();
    if (flags & 1) {
        s = {in.real(), in.real(), in.real(), in.real()};
        r = {in.real(), in.real(), in.real(), in.real(), in.real()};
        f = {in.real(), in.real(), in.real()};
    }
    const double x = in.real();
    double v = 0.0;
// One equation, printed (flag bit 7) or corrected, each name written once.
#define PAPER_EQ(name, ...) v = flags & 0x80 ? paper::printed::name(__VA_ARGS__) : paper::corrected::name(__VA_ARGS__)
    switch ((flags >> 1) % 15) {
        case 0: PAPER_EQ(eq11_bc_squared, s, x); break;
        case 1: PAPER_EQ(eq12_ad_squared, s, x); break;
        case 2: PAPER_EQ(eq13_neutral_squared, s); break;
        case 3: PAPER_EQ(eq14_lhs, s, x); break;
        case 4: PAPER_EQ(eq14_rhs, s, x); break;
        case 5: PAPER_EQ(eq15_beta1, s); break;
        case 6: PAPER_EQ(eq16_lhs, s, x); break;
        case 7: PAPER_EQ(eq16_rhs, s, x); break;
        case 8: PAPER_EQ(eq17_beta2, s); break;
        case 9: PAPER_EQ(eq23_lhs, r, x); break;
        case 10: PAPER_EQ(eq23_rhs, r, x); break;
        case 11: PAPER_EQ(eq24_alpha1, r); break;
        case 12: PAPER_EQ(eq27_lhs, f, x); break;
        case 13: PAPER_EQ(eq27_rhs, f, x); break;
        default: v = paper::corrected::eq27_alpha2(f); break;
    }
#undef PAPER_EQ
    REQUIRE(finite(v));
}

// tolerance.hpp: pins replaced, range sensitivities, perturbed pins and a few Monte Carlo samples.
void op_tolerance(const Mechanism& m, Input& in) {
    const std::uint8_t flags = in.byte();
    if (flags & 1) {
        PinDimensions d = pin_dimensions(m);
        const std::size_t j = in.byte() % pin_dimension_count;
        d[j] = flags & 2 ? in.real() : d[j] * (1.0 + in.real());
        const Mechanism w = with_pin_dimensions(m, d);
        check_ranges(w);
        return;
    }
    if (flags & 2) {
        const RangeSensitivity s = range_sensitivity(m);
        for (const auto& joint : s.values) {
            for (const auto& end : joint) {
                for (double v : end) REQUIRE(finite(v));
            }
        }
        return;
    }
    PinTolerances t{};
    for (DimensionTolerance& dt : t) dt.distribution = flags & 4 ? Distribution::normal : Distribution::uniform;
    const std::size_t j = in.byte() % pin_dimension_count;
    t[j].tolerance = in.real();
    const std::uint64_t seed = in.byte();
    if (flags & 8) {
        const PinDimensions d0 = pin_dimensions(m);
        const PinDimensions d = perturbed_pin_dimensions(d0, t, seed, in.byte());
        for (std::size_t k = 0; k < pin_dimension_count; ++k) {
            REQUIRE(finite(d[k]));
            // docs/errors.md N-6: a uniform draw never leaves ±tolerance, not even by rounding
            if (t[k].distribution == Distribution::uniform) REQUIRE(std::abs(d[k] - d0[k]) <= t[k].tolerance);
        }
        return;
    }
    const std::size_t samples = 1 + in.byte() % 4;
    const MonteCarloRanges mc = monte_carlo_ranges(m, t, samples, seed, 1);
    REQUIRE(mc.samples == samples && mc.dimensions.size() == samples * pin_dimension_count);
    for (double v : mc.dimensions) REQUIRE(finite(v));
    for (const RangeSamples* r : {&mc.steer, &mc.rear_pitch, &mc.front_pitch}) {
        for (std::size_t i = 0; i < samples; ++i) {
            if (r->status[i] != SampleStatus::valid) {
                REQUIRE(std::isnan(r->lo[i]) && std::isnan(r->hi[i]));  // documented: NaN without a range
                continue;
            }
            REQUIRE(finite(r->lo[i]) && finite(r->hi[i]) && r->lo[i] < 0.0 && 0.0 < r->hi[i]);
        }
    }
}

// transmission.hpp's remaining calls: oil of a move between two length sets, a joint's limits and check.
void op_oil_limits(const Mechanism& m, Input& in) {
    const Joint j = joint(in);
    const AngleInterval lim = joint_limits(m, j);
    REQUIRE(finite(lim.lo) && finite(lim.hi) && lim.lo < lim.hi);
    const double angle = in.real();
    try {
        check_joint_angle(m, j, angle, "angle");
        REQUIRE(angle >= lim.lo && angle <= lim.hi);
    } catch (const std::domain_error&) {
        REQUIRE(!(angle >= lim.lo && angle <= lim.hi));
    }
    const CylinderLengths from{in.real(), in.real(), in.real(), in.real()};
    const CylinderLengths to{in.real(), in.real(), in.real(), in.real()};
    const OilVolumes v = displaced_volumes(m.cylinder(), from, to);
    for (const OilVolume& o : {v.steer_right, v.steer_left, v.rear_pitch, v.front_pitch, v.total()}) {
        REQUIRE(finite(o.cap) && finite(o.rod));
    }
}

void op(const Mechanism& m, Input& in) {
    const std::uint8_t code = in.byte();
    const Limits check = code & 0x80 ? Limits::ignore : Limits::raise;
    if (trace) std::fprintf(stderr, "op %d%s\n", (code & 0x7f) % 16, code & 0x80 ? " (ignore)" : "");
    switch ((code & 0x7f) % 16) {
        case 0: return op_chain(m, in, check);
        case 1: return op_lengths(m, in, check);
        case 2: return op_joint_angle(m, in);
        case 3: return op_linkage(m, in);
        case 4: return op_batch(m, in, check);
        case 5: return op_workspace(m, in);
        case 6: return op_articulation(m, in);
        case 7: return op_transmission(m, in, check);
        case 8: return op_ik(m, in);
        case 9: return op_vehicle(m, in, check);
        case 10: return op_free_chain(in);
        case 11: return op_raw_linkage(m, in);
        case 12: return op_paper(m, in);
        case 13: return op_tolerance(m, in);
        case 14: return op_oil_limits(m, in);
        default: {
            const JointAngles q = angles(in);
            REQUIRE(m.within_limits(q) == completes([&] { m.require_within_limits(q); }));
            return;
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Input in(data, size);
    const std::uint8_t flag = in.byte();
    std::optional<Mechanism> m;
    if (flag & 1) {
        static const Mechanism reference = Mechanism::reference();
        m = reference;
    } else {
        const ChainLengths chain{in.real(), in.real(), in.real(), in.real()};
        const SteerGeometry steer{in.real(), in.real(), in.real(), in.real()};
        const RearPitchGeometry rear{in.real(), in.real(), in.real(), in.real(), in.real()};
        const FrontPitchGeometry front{in.real(), in.real(), in.real()};
        CylinderSpec spec{in.real(), in.real()};
        const double bore = in.real(), rod = in.real();
        if (flag & 2) {
            spec.bore_diameter = bore;
            spec.rod_diameter = rod;
        }
        const RollLimits roll{in.real(), in.real()};
        if (!completes([&] { m.emplace(chain, steer, rear, front, spec, roll); })) return 0;
    }
    check_ranges(*m);
    for (int k = 0; k < 16 && !in.empty(); ++k) completes([&] { op(*m, in); });
    return 0;
}
