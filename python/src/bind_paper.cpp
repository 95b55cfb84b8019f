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
            for (std::size_t i = 0; i < b.count; ++i) o[i] = naming_element(i, b.count, [&] { return f(g, in[i]); });
            return squeeze_scalar(out);
        },
        py::arg("g"), py::arg(arg),
        (std::string(doc) + " Elementwise over " + arg +
         " (any shape): float64 of its shape, a NumPy scalar for a scalar.")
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

// The functions both namespaces share; `ns` selects printed or corrected.
#define ASMKIN_BIND_PAPER(ns)                                                                                    \
    def_elementwise<SteerGeometry>(sub, "eq11_bc_squared", &paper::ns::eq11_bc_squared, "phi",                   \
                                   "Eq. (11): l_BC'^2 [m^2] at steer angle phi [rad].");                         \
    def_elementwise<SteerGeometry>(sub, "eq12_ad_squared", &paper::ns::eq12_ad_squared, "phi",                   \
                                   "Eq. (12): l_AD'^2 [m^2] at steer angle phi [rad].");                         \
    def_constant<SteerGeometry>(sub, "eq13_neutral_squared", &paper::ns::eq13_neutral_squared,                   \
                                "Eq. (13): l_AD^2 = l_BC^2 at phi = 0 [m^2].");                                  \
    def_elementwise<SteerGeometry>(sub, "eq14_lhs", &paper::ns::eq14_lhs, "delta_bc",                            \
                                   "Eq. (14), left side, for the elongation delta_bc = l_BC' - l_BC [m].");      \
    def_elementwise<SteerGeometry>(sub, "eq14_rhs", &paper::ns::eq14_rhs, "phi", "Eq. (14), right side [m^2]."); \
    def_constant<SteerGeometry>(sub, "eq15_beta1", &paper::ns::eq15_beta1, "Eq. (15): beta_1 [rad].");           \
    def_elementwise<SteerGeometry>(sub, "eq16_lhs", &paper::ns::eq16_lhs, "delta_ad",                            \
                                   "Eq. (16), left side, for the shortening delta_ad = l_AD - l_AD' [m].");      \
    def_elementwise<SteerGeometry>(sub, "eq16_rhs", &paper::ns::eq16_rhs, "phi", "Eq. (16), right side [m^2]."); \
    def_constant<SteerGeometry>(sub, "eq17_beta2", &paper::ns::eq17_beta2, "Eq. (17): beta_2 [rad].");           \
    def_elementwise<RearPitchGeometry>(sub, "eq23_lhs", &paper::ns::eq23_lhs, "delta_ef",                        \
                                       "Eq. (23), left side [m^2].");                                            \
    def_elementwise<RearPitchGeometry>(sub, "eq23_rhs", &paper::ns::eq23_rhs, "theta_r",                         \
                                       "Eq. (23), right side [m^2].");                                           \
    def_constant<RearPitchGeometry>(sub, "eq24_alpha1", &paper::ns::eq24_alpha1, "Eq. (24): alpha_1 [rad].");    \
    def_elementwise<FrontPitchGeometry>(sub, "eq27_lhs", &paper::ns::eq27_lhs, "delta_cd",                       \
                                        "Eq. (27), left side, for the elongation delta_cd = l_C'D - l_CD [m]."); \
    def_elementwise<FrontPitchGeometry>(sub, "eq27_rhs", &paper::ns::eq27_rhs, "theta_f",                        \
                                        "Eq. (27), right side [m^2].");

}  // namespace

void bind_paper(py::module_& m) {
    py::module_ paper_module = m.def_submodule(
        "paper",
        "The paper's closed forms (14)-(17), (23)-(24), (27) and (11)-(13): `printed` exactly as printed, THE "
        "PAPER'S TEXT, and `corrected` as derived from the paper's own geometry (docs/errata.md). The library's "
        "model does not use them.");
    {
        py::module_ sub = paper_module.def_submodule(
            "printed",
            "The closed forms exactly as printed in the paper, errors included (docs/errata.md). For the "
            "printed eq. (23) delta_ef is read as the printed left side uses it (a shortening).");
        ASMKIN_BIND_PAPER(printed)
    }
    {
        py::module_ sub = paper_module.def_submodule(
            "corrected",
            "The closed forms corrected against the paper's geometric equations (docs/errata.md, E1-E7). "
            "delta_ef is the elongation l_EF' - l_EF.");
        ASMKIN_BIND_PAPER(corrected)
        def_constant<FrontPitchGeometry>(sub, "eq27_alpha2", &paper::corrected::eq27_alpha2,
                                         "alpha_2 of eq. (27), left undefined by the paper: atan(l_BC / l_AB) [rad].");
    }
}

#undef ASMKIN_BIND_PAPER

}  // namespace asmkin::python
