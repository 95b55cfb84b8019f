// The vectorised sin/cos of the batch kernels (detail/vector_trig.hpp) against libm, and the batch
// kernels' independence of the block and thread partition.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "asmkin/batch.hpp"
#include "asmkin/detail/batch_kernels.hpp"
#include "asmkin/detail/vector_trig.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;
using detail::SimdBackend;

namespace {

// Distance in units in the last place between two finite doubles of the same sign, counted through
// their ordered bit patterns (so 0.0 and -0.0 are 0 apart and a sign change counts the ulps via zero).
std::int64_t ulp_distance(double a, double b) {
    auto key = [](double x) {
        std::int64_t i;
        std::memcpy(&i, &x, sizeof(i));
        return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
    };
    const std::int64_t d = key(a) - key(b);
    return d < 0 ? -d : d;
}

std::vector<SimdBackend> available_backends() {
    std::vector<SimdBackend> v;
    for (SimdBackend b : {SimdBackend::scalar, SimdBackend::avx2, SimdBackend::avx512}) {
        if (detail::simd_available(b)) v.push_back(b);
    }
    return v;
}

std::vector<double> uniform(std::size_t n, double lo, double hi, unsigned seed) {
    Random rng(seed);
    std::vector<double> x(n);
    for (double& v : x) v = rng.uniform(lo, hi);
    return x;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("vector_trig: the scalar backend is always there, and the active one is available", "[vector_trig]") {
    CHECK(detail::simd_available(SimdBackend::scalar));
    CHECK(detail::simd_available(detail::simd_backend()));
    CHECK(std::string(detail::to_string(SimdBackend::avx2)) == "avx2");
    CHECK(std::string(detail::to_string(SimdBackend::avx512)) == "avx512");
    CHECK(std::string(detail::to_string(SimdBackend::scalar)) == "scalar");
    for (SimdBackend b : {SimdBackend::avx2, SimdBackend::avx512}) {
        if (detail::simd_available(b)) continue;
        double x = 0.1, s, c;
        CHECK_THROWS_AS(detail::sincos(b, &x, 1, &s, &c), std::invalid_argument);
    }
    WARN("active SIMD backend: " << detail::to_string(detail::simd_backend()));
}

TEST_CASE("vector_trig: every backend within 1 ulp of libm sin and cos; AVX2 and AVX-512 agree bit for bit",
          "[vector_trig]") {
    // Joint-range angles, a full turn, larger arguments (the range reduction), arguments beyond the
    // vector path's limit (std::sin/std::cos there), tiny ones and exact values; and the doubles nearest
    // k pi/2 and their neighbours, where the reduction cancels most.
    std::vector<std::vector<double>> sets = {uniform(40009, -0.6, 0.6, 1),       uniform(40009, -3.2, 3.2, 2),
                                             uniform(20001, -1000.0, 1000.0, 3), uniform(20001, -1e5, 1e5, 4),
                                             uniform(501, -1e8, 1e8, 5),         uniform(257, -1e300, 1e300, 6),
                                             uniform(257, -1e-9, 1e-9, 7)};
    sets.push_back({0.0,
                    -0.0,
                    5e-324,
                    -5e-324,
                    1e-310,
                    0x1p-27,
                    -0x1p-27,
                    0x1.fffffffffffffp-28,
                    0.78,
                    -0.78,
                    std::nextafter(0.78, 1.0),
                    1.0,
                    -1.0,
                    3.141592653589793,
                    1.5707963267948966,
                    -1.5707963267948966,
                    6.283185307179586,
                    1e5,
                    -1e5,
                    std::nextafter(1e5, 2e5),
                    1e22,
                    std::numeric_limits<double>::max(),
                    -std::numeric_limits<double>::max()});
    std::vector<double> near_zeros;
    for (int k = -64000; k <= 64000; k += (k > -100 && k < 100) ? 1 : 37) {
        const double x = k * 1.5707963267948966192313216916397514;
        near_zeros.insert(near_zeros.end(), {x, std::nextafter(x, 1e300), std::nextafter(x, -1e300)});
    }
    sets.push_back(near_zeros);
    std::vector<std::vector<double>> first_s, first_c;
    for (SimdBackend b : available_backends()) {
        CAPTURE(detail::to_string(b));
        std::int64_t worst = 0;
        double worst_x = 0.0;
        std::vector<std::vector<double>> all_s, all_c;
        for (const std::vector<double>& x : sets) {
            std::vector<double> s(x.size()), c(x.size());
            detail::sincos(b, x.data(), x.size(), s.data(), c.data());
            for (std::size_t i = 0; i < x.size(); ++i) {
                const std::int64_t d = std::max(ulp_distance(s[i], std::sin(x[i])), ulp_distance(c[i], std::cos(x[i])));
                if (d > worst) worst = d, worst_x = x[i];
            }
            all_s.push_back(s);
            all_c.push_back(c);
        }
        CAPTURE(worst, worst_x);
        CHECK(worst <= 1);
        WARN(detail::to_string(b) << ": largest difference from libm " << worst << " ulp (x = " << worst_x << ")");
        if (b == SimdBackend::scalar) continue;
        if (first_s.empty()) {
            first_s = all_s, first_c = all_c;
        } else {
            for (std::size_t k = 0; k < sets.size(); ++k) {
                CHECK(same_bits(all_s[k], first_s[k]));
                CHECK(same_bits(all_c[k], first_c[k]));
            }
        }
    }
}

TEST_CASE("vector_trig: signed zero, NaN and infinities", "[vector_trig]") {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> x = {0.0, -0.0, inf, -inf, nan};
    for (SimdBackend b : available_backends()) {
        CAPTURE(detail::to_string(b));
        std::vector<double> s(x.size()), c(x.size());
        detail::sincos(b, x.data(), x.size(), s.data(), c.data());
        CHECK(s[0] == 0.0);
        CHECK_FALSE(std::signbit(s[0]));
        CHECK(s[1] == 0.0);
        CHECK(std::signbit(s[1]));
        CHECK(c[0] == 1.0);
        CHECK(c[1] == 1.0);
        for (std::size_t i = 2; i < x.size(); ++i) {
            CHECK(std::isnan(s[i]));
            CHECK(std::isnan(c[i]));
        }
    }
}

TEST_CASE("vector_trig: a value gives the same bits wherever it sits and however the array is split", "[vector_trig]") {
    const std::vector<double> x = uniform(1000, -3.2, 3.2, 7);
    for (SimdBackend b : available_backends()) {
        CAPTURE(detail::to_string(b));
        std::vector<double> s(x.size()), c(x.size());
        detail::sincos(b, x.data(), x.size(), s.data(), c.data());
        // Odd pieces: every tail length 1 ... 8 and every misalignment.
        for (std::size_t piece : {1u, 3u, 5u, 7u, 9u, 13u, 64u, 999u}) {
            CAPTURE(piece);
            std::vector<double> sp(x.size()), cp(x.size());
            for (std::size_t i = 0; i < x.size(); i += piece) {
                const std::size_t k = std::min(piece, x.size() - i);
                detail::sincos(b, x.data() + i, k, sp.data() + i, cp.data() + i);
            }
            CHECK(same_bits(s, sp));
            CHECK(same_bits(c, cp));
        }
        // n = 0 writes nothing.
        double guard = -7.0;
        detail::sincos(b, x.data(), 0, &guard, &guard);
        CHECK(guard == -7.0);
    }
}

TEST_CASE("batch kernels: the same bits for any thread count and any split of the batch", "[vector_trig][batch]") {
    const Mechanism m = Mechanism::reference();
    const JointRanges& r = m.joint_ranges();
    const std::size_t n = 3 * detail::batch_min_per_thread + 77;  // enough for three threads, a ragged tail
    const std::vector<double> tr = uniform(n, r.rear_pitch.lo, r.rear_pitch.hi, 11);
    const std::vector<double> ph = uniform(n, r.steer.lo, r.steer.hi, 12);
    const std::vector<double> ps = uniform(n, m.roll_limits().lo, m.roll_limits().hi, 13);
    const std::vector<double> tf = uniform(n, r.front_pitch.lo, r.front_pitch.hi, 14);
    const std::vector<double> pose = uniform(6 * n, -2.0, 2.0, 15);
    const std::vector<double> pts = uniform(3 * n, -1.0, 1.0, 16);
    const JointArrays q{tr.data(), ph.data(), ps.data(), tf.data()};

    std::vector<double> T1(16 * n), W1(3 * n), P1(3 * n);
    detail::forward_batch(m, q, pose.data(), n, T1.data(), Limits::raise, 1);
    detail::points_batch(m, q, pts.data(), pose.data(), n, W1.data(), Limits::raise, 1);
    detail::points_batch(m, q, nullptr, nullptr, n, P1.data(), Limits::raise, 1);
    for (unsigned threads : {2u, 3u, 0u}) {
        CAPTURE(threads);
        std::vector<double> T(16 * n), W(3 * n), P(3 * n);
        detail::forward_batch(m, q, pose.data(), n, T.data(), Limits::raise, threads);
        detail::points_batch(m, q, pts.data(), pose.data(), n, W.data(), Limits::raise, threads);
        detail::points_batch(m, q, nullptr, nullptr, n, P.data(), Limits::raise, threads);
        CHECK(same_bits(T, T1));
        CHECK(same_bits(W, W1));
        CHECK(same_bits(P, P1));
    }
    // Element by element (every block boundary and tail moves) gives the same bits too.
    std::vector<double> T(16 * n), P(3 * n);
    for (std::size_t i = 0; i < n; i += 4093) {
        const std::size_t k = std::min<std::size_t>(37, n - i);
        const JointArrays qi{tr.data() + i, ph.data() + i, ps.data() + i, tf.data() + i};
        std::vector<double> Ti(16 * k), Pi(3 * k);
        forward_batch(m, qi, pose.data() + 6 * i, k, Ti.data());
        points_batch(m, qi, nullptr, nullptr, k, Pi.data());
        CHECK(std::memcmp(Ti.data(), T1.data() + 16 * i, Ti.size() * sizeof(double)) == 0);
        CHECK(std::memcmp(Pi.data(), P1.data() + 3 * i, Pi.size() * sizeof(double)) == 0);
    }
}

TEST_CASE("batch kernels: large outputs (non-temporal stores) give the bits of small ones", "[vector_trig][batch]") {
    const Mechanism m = Mechanism::reference();
    const JointRanges& r = m.joint_ranges();
    const std::size_t n = 400003;  // 9.6 MB of points, 51 MB of transforms: both streamed
    const std::vector<double> tr = uniform(n, r.rear_pitch.lo, r.rear_pitch.hi, 31);
    const std::vector<double> ph = uniform(n, r.steer.lo, r.steer.hi, 32);
    const std::vector<double> ps = uniform(n, m.roll_limits().lo, m.roll_limits().hi, 33);
    const std::vector<double> tf = uniform(n, r.front_pitch.lo, r.front_pitch.hi, 34);
    const std::vector<double> pts = uniform(3 * n, -1.0, 1.0, 35);
    const JointArrays q{tr.data(), ph.data(), ps.data(), tf.data()};
    std::vector<double> P(3 * n), Q(3 * n), T(16 * n);
    points_batch(m, q, nullptr, nullptr, n, P.data());
    points_batch(m, q, pts.data(), nullptr, n, Q.data());
    forward_batch(m, q, nullptr, n, T.data());
    for (std::size_t i = 0; i < n; i += 9973) {
        const std::size_t k = std::min<std::size_t>(1001, n - i);
        const JointArrays qi{tr.data() + i, ph.data() + i, ps.data() + i, tf.data() + i};
        std::vector<double> Pi(3 * k), Qi(3 * k), Ti(16 * k);
        points_batch(m, qi, nullptr, nullptr, k, Pi.data());
        points_batch(m, qi, pts.data() + 3 * i, nullptr, k, Qi.data());
        forward_batch(m, qi, nullptr, k, Ti.data());
        CHECK(std::memcmp(Pi.data(), P.data() + 3 * i, Pi.size() * sizeof(double)) == 0);
        CHECK(std::memcmp(Qi.data(), Q.data() + 3 * i, Qi.size() * sizeof(double)) == 0);
        CHECK(std::memcmp(Ti.data(), T.data() + 16 * i, Ti.size() * sizeof(double)) == 0);
    }
    // An output that is 8- but not 16-byte aligned is written with ordinary stores, to the same bits.
    std::vector<double> U(3 * n + 1);
    double* odd = reinterpret_cast<std::uintptr_t>(U.data()) % 16 == 0 ? U.data() + 1 : U.data();
    std::vector<double> V(3 * n);
    points_batch(m, q, nullptr, nullptr, n, odd);
    std::memcpy(V.data(), odd, V.size() * sizeof(double));
    CHECK(same_bits(V, P));
}

TEST_CASE("batch kernels: closed forms against the scalar chain; errors name the first bad element",
          "[vector_trig][batch]") {
    for (const auto& entry : test_mechanisms()) {
        const Mechanism& m = entry.second;
        CAPTURE(entry.first);
        const JointRanges& r = m.joint_ranges();
        const std::size_t n = 2 * detail::batch_min_per_thread + 5;
        const std::vector<double> tr = uniform(n, r.rear_pitch.lo, r.rear_pitch.hi, 21);
        std::vector<double> ph = uniform(n, r.steer.lo, r.steer.hi, 22);
        const std::vector<double> ps = uniform(n, m.roll_limits().lo, m.roll_limits().hi, 23);
        const std::vector<double> tf = uniform(n, r.front_pitch.lo, r.front_pitch.hi, 24);
        const std::vector<double> pose = uniform(6 * n, -2.0, 2.0, 25);
        const std::vector<double> pts = uniform(3 * n, -1.0, 1.0, 26);
        const JointArrays q{tr.data(), ph.data(), ps.data(), tf.data()};
        std::vector<double> T(16 * n), W(3 * n);
        detail::forward_batch(m, q, pose.data(), n, T.data(), Limits::raise, 2);
        detail::points_batch(m, q, pts.data(), pose.data(), n, W.data(), Limits::raise, 2);
        double worst_T = 0.0, worst_W = 0.0;
        for (std::size_t i = 0; i < n; i += 97) {
            const JointAngles qi{tr[i], ph[i], ps[i], tf[i]};
            const RearPose pi{pose[6 * i],     pose[6 * i + 1], pose[6 * i + 2],
                              pose[6 * i + 3], pose[6 * i + 4], pose[6 * i + 5]};
            const Eigen::Matrix4d F = m.forward(qi, pi);
            for (int k = 0; k < 16; ++k) worst_T = std::max(worst_T, std::abs(T[16 * i + k] - F(k / 4, k % 4)));
            const Eigen::Vector3d w = m.point_in_world(qi, {pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]}, pi);
            for (int k = 0; k < 3; ++k) worst_W = std::max(worst_W, std::abs(W[3 * i + k] - w[k]));
        }
        CAPTURE(worst_T, worst_W);
        CHECK(worst_T < 1e-14);  // entries of order 1 (rotation) and a few metres (translation)
        CHECK(worst_W < 1e-14);

        // Two bad elements in the second thread's half: the first one is named, whatever the threads.
        ph[n - 10] = r.steer.hi + 0.1;
        ph[n - 3] = std::numeric_limits<double>::quiet_NaN();
        for (unsigned threads : {1u, 2u}) {
            // The check is fused into the kernel: blocks before the bad element's may have been written,
            // the bad element itself never is.
            std::vector<double> out(3 * n, -1.0);
            ASMKIN_CHECK_THROWS_CONTAINING(
                detail::points_batch(m, q, nullptr, nullptr, n, out.data(), Limits::raise, threads), std::domain_error,
                "phi[" + std::to_string(n - 10) + "]");
            for (int k = 0; k < 3; ++k) CHECK(out[3 * (n - 10) + k] == -1.0);
            ASMKIN_CHECK_THROWS_CONTAINING(
                detail::points_batch(m, q, nullptr, nullptr, n, out.data(), Limits::ignore, threads),
                std::invalid_argument, "phi[" + std::to_string(n - 3) + "]");
            for (int k = 0; k < 3; ++k) CHECK(out[3 * (n - 3) + k] == -1.0);
            // A batch that fits in one block is checked whole before anything is written.
            const std::size_t b = detail::batch_block;
            std::vector<double> few(3 * b, -1.0);
            const JointArrays tail{tr.data() + n - b, ph.data() + n - b, ps.data() + n - b, tf.data() + n - b};
            CHECK_THROWS_AS(detail::points_batch(m, tail, nullptr, nullptr, b, few.data(), Limits::raise, threads),
                            std::domain_error);
            for (double v : few) CHECK(v == -1.0);
        }
        ph[n - 10] = ph[n - 3] = 0.0;
    }
}

TEST_CASE("batch_threads: one thread for small batches, the request or the hardware for large ones",
          "[vector_trig][batch]") {
    CHECK(detail::batch_threads(0, 0) == 1);
    CHECK(detail::batch_threads(1000, 0) == 1);
    CHECK(detail::batch_threads(1000, 4) == 1);
    CHECK(detail::batch_threads(4 * detail::batch_min_per_thread, 2) == 2);
    CHECK(detail::batch_threads(4 * detail::batch_min_per_thread, 1) == 1);
    CHECK(detail::batch_threads(100 * detail::batch_min_per_thread, 0) >= 1);
}
