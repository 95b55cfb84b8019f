// asmkin.paper.printed and asmkin.paper.corrected: the paper's closed forms as printed and corrected
// (docs/errata.md). Each takes the geometry and a scalar or array angle or Δ, elementwise.

#include "arrays.hpp"
#include "asmkin/paper.hpp"
#include "bindings.hpp"

namespace asmkin::python {

namespace {

template <class G>
void def_elementwise(py::module_& m, const char* name, double (*f)(const G&, double), const char* arg,
                     const char* doc) {
    m.def(
        name,
        [f, arg](const G& g, const py::object& x) {
            g.validate();
            Broadcast b = broadcast({{arg, x}});
            py::array_t<double> out = new_array(b.shape, {});
            double* o = out.mutable_data();
            const double* in = b.data(0);
            for (std::size_t i = 0; i < b.count; ++i) {
                try {
                    o[i] = f(g, in[i]);
                } catch (const std::invalid_argument& e) {
                    throw std::invalid_argument(indexed(e.what(), i, b.count));  // names the element
                }
            }
            return squeeze_scalar(out);
        },
        py::arg("g"), py::arg(arg),
        (std::string(doc) + R"pbdoc(
Raises
------
ValueError
    If `g` fails its validation, or for a non-finite )pbdoc" +
         arg + R"pbdoc( (the message names the element) or a
    value whose result overflows.
)pbdoc")
            .c_str());
}

template <class G>
void def_constant(py::module_& m, const char* name, double (*f)(const G&), const char* doc) {
    m.def(
        name,
        [f](const G& g) {
            g.validate();
            return f(g);
        },
        py::arg("g"), doc);
}

// The docstrings of both namespaces; def_elementwise appends the Raises section.
constexpr const char* eq11_doc = R"pbdoc(
Eq. (11): l_BC'² at steer angle φ.

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : SteerGeometry
    The steer trapezoid (Fig. 4(b)).
phi : array_like of float, any shape
    Steer angle φ [rad], elementwise.

Returns
-------
numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
    l_BC'² [m²].
)pbdoc";

constexpr const char* eq12_doc = R"pbdoc(
Eq. (12): l_AD'² at steer angle φ (errata E1).

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : SteerGeometry
    The steer trapezoid (Fig. 4(b)).
phi : array_like of float, any shape
    Steer angle φ [rad], elementwise.

Returns
-------
numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
    l_AD'² [m²].
)pbdoc";

constexpr const char* eq13_doc = R"pbdoc(
Eq. (13): the neutral length squared, l_AD² = l_BC² at φ = 0.

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : SteerGeometry
    The steer trapezoid (Fig. 4(b)).

Returns
-------
float
    l_AD² = l_BC² [m²].

Raises
------
ValueError
    If `g` fails its validation.
)pbdoc";

constexpr const char* eq14_lhs_doc = R"pbdoc(
Eq. (14), left side, for the elongation delta_bc = l_BC' − l_BC (errata E2).

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : SteerGeometry
    The steer trapezoid (Fig. 4(b)).
delta_bc : array_like of float, any shape
    The elongation Δ = l_BC' − l_BC [m], elementwise.

Returns
-------
numpy.ndarray of float64, shape of `delta_bc`, or numpy.float64 for a scalar
    The left side [m²].
)pbdoc";

constexpr const char* eq14_rhs_doc = R"pbdoc(
Eq. (14), right side.

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : SteerGeometry
    The steer trapezoid (Fig. 4(b)).
phi : array_like of float, any shape
    Steer angle φ [rad], elementwise.

Returns
-------
numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
    The right side [m²].
)pbdoc";

constexpr const char* eq15_doc = R"pbdoc(
Eq. (15): the angle β1.

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : SteerGeometry
    The steer trapezoid (Fig. 4(b)).

Returns
-------
float
    β1 [rad].

Raises
------
ValueError
    If `g` fails its validation.
)pbdoc";

constexpr const char* eq16_lhs_doc = R"pbdoc(
Eq. (16), left side, for the shortening delta_ad = l_AD − l_AD' (errata E3).

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : SteerGeometry
    The steer trapezoid (Fig. 4(b)).
delta_ad : array_like of float, any shape
    The shortening Δ = l_AD − l_AD' [m], elementwise.

Returns
-------
numpy.ndarray of float64, shape of `delta_ad`, or numpy.float64 for a scalar
    The left side [m²].
)pbdoc";

constexpr const char* eq16_rhs_doc = R"pbdoc(
Eq. (16), right side.

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : SteerGeometry
    The steer trapezoid (Fig. 4(b)).
phi : array_like of float, any shape
    Steer angle φ [rad], elementwise.

Returns
-------
numpy.ndarray of float64, shape of `phi`, or numpy.float64 for a scalar
    The right side [m²].
)pbdoc";

constexpr const char* eq17_doc = R"pbdoc(
Eq. (17): the angle β2 (errata E4).

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : SteerGeometry
    The steer trapezoid (Fig. 4(b)).

Returns
-------
float
    β2 [rad].

Raises
------
ValueError
    If `g` fails its validation.
)pbdoc";

constexpr const char* eq23_lhs_doc = R"pbdoc(
Eq. (23), left side (errata E5).

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : RearPitchGeometry
    The rear pitch mechanism (Fig. 6).
delta_ef : array_like of float, any shape
    Δ of l_EF [m], elementwise: a shortening as the printed left side uses it, the elongation
    l_EF' − l_EF in ``corrected``.

Returns
-------
numpy.ndarray of float64, shape of `delta_ef`, or numpy.float64 for a scalar
    The left side [m²].
)pbdoc";

constexpr const char* eq23_rhs_doc = R"pbdoc(
Eq. (23), right side (errata E5).

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : RearPitchGeometry
    The rear pitch mechanism (Fig. 6).
theta_r : array_like of float, any shape
    Rear pitch θr [rad], elementwise.

Returns
-------
numpy.ndarray of float64, shape of `theta_r`, or numpy.float64 for a scalar
    The right side [m²].
)pbdoc";

constexpr const char* eq24_doc = R"pbdoc(
Eq. (24): the angle α1.

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : RearPitchGeometry
    The rear pitch mechanism (Fig. 6).

Returns
-------
float
    α1 [rad].

Raises
------
ValueError
    If `g` fails its validation.
)pbdoc";

constexpr const char* eq27_lhs_doc = R"pbdoc(
Eq. (27), left side, for the elongation delta_cd = l_C'D − l_CD.

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : FrontPitchGeometry
    The front pitch mechanism (Fig. 7).
delta_cd : array_like of float, any shape
    The elongation Δ = l_C'D − l_CD [m], elementwise.

Returns
-------
numpy.ndarray of float64, shape of `delta_cd`, or numpy.float64 for a scalar
    The left side [m²].
)pbdoc";

constexpr const char* eq27_rhs_doc = R"pbdoc(
Eq. (27), right side (errata E6, E7).

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
g : FrontPitchGeometry
    The front pitch mechanism (Fig. 7).
theta_f : array_like of float, any shape
    Front pitch θf [rad], elementwise.

Returns
-------
numpy.ndarray of float64, shape of `theta_f`, or numpy.float64 for a scalar
    The right side [m²].
)pbdoc";

constexpr const char* eq27_alpha2_doc = R"pbdoc(
α2 of eq. (27), left undefined by the paper: atan(l_BC / l_AB) (docs/errata.md, E7).

Parameters
----------
g : FrontPitchGeometry
    The front pitch mechanism (Fig. 7).

Returns
-------
float
    α2 [rad].

Raises
------
ValueError
    If `g` fails its validation.
)pbdoc";

// The functions both namespaces share; `ns` selects printed or corrected.
#define ASMKIN_BIND_PAPER(ns)                                                                             \
    def_elementwise<SteerGeometry>(sub, "eq11_bc_squared", &paper::ns::eq11_bc_squared, "phi", eq11_doc); \
    def_elementwise<SteerGeometry>(sub, "eq12_ad_squared", &paper::ns::eq12_ad_squared, "phi", eq12_doc); \
    def_constant<SteerGeometry>(sub, "eq13_neutral_squared", &paper::ns::eq13_neutral_squared, eq13_doc); \
    def_elementwise<SteerGeometry>(sub, "eq14_lhs", &paper::ns::eq14_lhs, "delta_bc", eq14_lhs_doc);      \
    def_elementwise<SteerGeometry>(sub, "eq14_rhs", &paper::ns::eq14_rhs, "phi", eq14_rhs_doc);           \
    def_constant<SteerGeometry>(sub, "eq15_beta1", &paper::ns::eq15_beta1, eq15_doc);                     \
    def_elementwise<SteerGeometry>(sub, "eq16_lhs", &paper::ns::eq16_lhs, "delta_ad", eq16_lhs_doc);      \
    def_elementwise<SteerGeometry>(sub, "eq16_rhs", &paper::ns::eq16_rhs, "phi", eq16_rhs_doc);           \
    def_constant<SteerGeometry>(sub, "eq17_beta2", &paper::ns::eq17_beta2, eq17_doc);                     \
    def_elementwise<RearPitchGeometry>(sub, "eq23_lhs", &paper::ns::eq23_lhs, "delta_ef", eq23_lhs_doc);  \
    def_elementwise<RearPitchGeometry>(sub, "eq23_rhs", &paper::ns::eq23_rhs, "theta_r", eq23_rhs_doc);   \
    def_constant<RearPitchGeometry>(sub, "eq24_alpha1", &paper::ns::eq24_alpha1, eq24_doc);               \
    def_elementwise<FrontPitchGeometry>(sub, "eq27_lhs", &paper::ns::eq27_lhs, "delta_cd", eq27_lhs_doc); \
    def_elementwise<FrontPitchGeometry>(sub, "eq27_rhs", &paper::ns::eq27_rhs, "theta_f", eq27_rhs_doc);

}  // namespace

void bind_paper(py::module_& m) {
    py::module_ paper_module = m.def_submodule("paper",
                                               R"pbdoc(
The paper's closed forms (11)–(13), (14)–(17), (23)–(24) and (27), printed and corrected.

`printed` holds them exactly as printed, THE PAPER'S TEXT, and `corrected` as derived from the paper's own
geometry (docs/errata.md). The library's model does not use them: it computes every length from the
geometric equations (7)–(10), (18)–(22), (25). Each function takes the geometry and a scalar or array angle
or Δ, elementwise.
)pbdoc");
    {
        py::module_ sub = paper_module.def_submodule("printed",
                                                     R"pbdoc(
The closed forms exactly as printed in the paper, errors included (docs/errata.md).

For the printed eq. (23) delta_ef is read as the printed left side uses it (a shortening).
)pbdoc");
        ASMKIN_BIND_PAPER(printed)
    }
    {
        py::module_ sub = paper_module.def_submodule("corrected",
                                                     R"pbdoc(
The closed forms corrected against the paper's geometric equations (docs/errata.md, E1–E7).

delta_ef is the elongation l_EF' − l_EF.
)pbdoc");
        ASMKIN_BIND_PAPER(corrected)
        def_constant<FrontPitchGeometry>(sub, "eq27_alpha2", &paper::corrected::eq27_alpha2, eq27_alpha2_doc);
    }
}

#undef ASMKIN_BIND_PAPER

}  // namespace asmkin::python
