// asmkin.paper.printed and asmkin.paper.corrected: the paper's closed forms as printed and corrected
// (docs/errata.md). Each takes the geometry and a scalar or array angle or Δ, elementwise.

#include "arrays.hpp"
#include "asmkin/paper.hpp"
#include "bindings.hpp"

namespace asmkin::python {

namespace {

// The numpydoc parts of every docstring below: the geometry each equation takes, and the note on the two
// namespaces.
template <class G>
const char* geometry_doc();
template <>
const char* geometry_doc<SteerGeometry>() {
    return "g : SteerGeometry\n    The steer trapezoid (Fig. 4(b)).\n";
}
template <>
const char* geometry_doc<RearPitchGeometry>() {
    return "g : RearPitchGeometry\n    The rear pitch mechanism (Fig. 6).\n";
}
template <>
const char* geometry_doc<FrontPitchGeometry>() {
    return "g : FrontPitchGeometry\n    The front pitch mechanism (Fig. 7).\n";
}

constexpr const char* namespaces_doc = R"pbdoc(

``printed``: as the paper prints it; ``corrected``: derived again from its geometry (docs/errata.md).

Parameters
----------
)pbdoc";

// `summary` of the equation, `arg_doc` the meaning and unit of `arg`, `result_doc` those of the value.
template <class G>
void def_elementwise(py::module_& m, const char* name, double (*f)(const G&, double), const char* arg,
                     const char* summary, const char* arg_doc, const char* result_doc) {
    m.def(
        name,
        [f, arg](const G& g, const py::object& x) {
            g.validate();
            Broadcast b = broadcast({{arg, x}});
            py::array_t<double> out = new_array(b.shape, {});
            double* o = out.mutable_data();
            const double* in = b.data(0);
            for (std::size_t i = 0; i < b.count; ++i) o[i] = naming_element(i, b.count, [&] { return f(g, in[i]); });
            return squeeze_scalar(out);
        },
        py::arg("g"), py::arg(arg),
        (std::string("\n") + summary + namespaces_doc + geometry_doc<G>() + arg +
         " : array_like of float, any shape\n    " + arg_doc + R"pbdoc(, elementwise.

Returns
-------
numpy.ndarray of float64, shape of `)pbdoc" +
         arg + R"pbdoc(`, or numpy.float64 for a scalar
    )pbdoc" +
         result_doc + R"pbdoc(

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
void def_constant(py::module_& m, const char* name, double (*f)(const G&), const char* summary,
                  const char* result_doc) {
    m.def(
        name,
        [f](const G& g) {
            g.validate();
            return f(g);
        },
        py::arg("g"),
        (std::string("\n") + summary + namespaces_doc + geometry_doc<G>() + R"pbdoc(
Returns
-------
float
    )pbdoc" +
         result_doc + R"pbdoc(

Raises
------
ValueError
    If `g` fails its validation.
)pbdoc")
            .c_str());
}

// The functions both namespaces share; `ns` selects printed or corrected.
#define ASMKIN_BIND_PAPER(ns)                                                                                       \
    def_elementwise<SteerGeometry>(sub, "eq11_bc_squared", &paper::ns::eq11_bc_squared, "phi",                      \
                                   "Eq. (11): l_BC'² at steer angle φ.", "Steer angle φ [rad]", "l_BC'² [m²].");    \
    def_elementwise<SteerGeometry>(sub, "eq12_ad_squared", &paper::ns::eq12_ad_squared, "phi",                      \
                                   "Eq. (12): l_AD'² at steer angle φ (errata E1).", "Steer angle φ [rad]",         \
                                   "l_AD'² [m²].");                                                                 \
    def_constant<SteerGeometry>(sub, "eq13_neutral_squared", &paper::ns::eq13_neutral_squared,                      \
                                "Eq. (13): the neutral length squared, l_AD² = l_BC² at φ = 0.",                    \
                                "l_AD² = l_BC² [m²].");                                                             \
    def_elementwise<SteerGeometry>(sub, "eq14_lhs", &paper::ns::eq14_lhs, "delta_bc",                               \
                                   "Eq. (14), left side, for the elongation delta_bc = l_BC' − l_BC (errata E2).",  \
                                   "The elongation Δ = l_BC' − l_BC [m]", "The left side [m²].");                   \
    def_elementwise<SteerGeometry>(sub, "eq14_rhs", &paper::ns::eq14_rhs, "phi", "Eq. (14), right side.",           \
                                   "Steer angle φ [rad]", "The right side [m²].");                                  \
    def_constant<SteerGeometry>(sub, "eq15_beta1", &paper::ns::eq15_beta1, "Eq. (15): the angle β1.", "β1 [rad]."); \
    def_elementwise<SteerGeometry>(sub, "eq16_lhs", &paper::ns::eq16_lhs, "delta_ad",                               \
                                   "Eq. (16), left side, for the shortening delta_ad = l_AD − l_AD' (errata E3).",  \
                                   "The shortening Δ = l_AD − l_AD' [m]", "The left side [m²].");                   \
    def_elementwise<SteerGeometry>(sub, "eq16_rhs", &paper::ns::eq16_rhs, "phi", "Eq. (16), right side.",           \
                                   "Steer angle φ [rad]", "The right side [m²].");                                  \
    def_constant<SteerGeometry>(sub, "eq17_beta2", &paper::ns::eq17_beta2, "Eq. (17): the angle β2 (errata E4).",   \
                                "β2 [rad].");                                                                       \
    def_elementwise<RearPitchGeometry>(sub, "eq23_lhs", &paper::ns::eq23_lhs, "delta_ef",                           \
                                       "Eq. (23), left side (errata E5).",                                          \
                                       "Δ of l_EF [m]: a shortening as the printed left side uses it, the "        \
                                       "elongation\n    l_EF' − l_EF in ``corrected``",                             \
                                       "The left side [m²].");                                                      \
    def_elementwise<RearPitchGeometry>(sub, "eq23_rhs", &paper::ns::eq23_rhs, "theta_r",                            \
                                       "Eq. (23), right side (errata E5).", "Rear pitch θr [rad]",                  \
                                       "The right side [m²].");                                                     \
    def_constant<RearPitchGeometry>(sub, "eq24_alpha1", &paper::ns::eq24_alpha1, "Eq. (24): the angle α1.",         \
                                    "α1 [rad].");                                                                   \
    def_elementwise<FrontPitchGeometry>(sub, "eq27_lhs", &paper::ns::eq27_lhs, "delta_cd",                          \
                                        "Eq. (27), left side, for the elongation delta_cd = l_C'D − l_CD.",         \
                                        "The elongation Δ = l_C'D − l_CD [m]", "The left side [m²].");              \
    def_elementwise<FrontPitchGeometry>(sub, "eq27_rhs", &paper::ns::eq27_rhs, "theta_f",                           \
                                        "Eq. (27), right side (errata E6, E7).", "Front pitch θf [rad]",            \
                                        "The right side [m²].");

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
        def_constant<FrontPitchGeometry>(sub, "eq27_alpha2", &paper::corrected::eq27_alpha2,
                                         "α2 of eq. (27), left undefined by the paper: atan(l_BC / l_AB) "
                                         "(docs/errata.md, E7).",
                                         "α2 [rad].");
    }
}

#undef ASMKIN_BIND_PAPER

}  // namespace asmkin::python
