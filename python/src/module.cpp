// The extension module `rcbf`; `import rcbf.qp` etc. work because each submodule is also put in sys.modules.
#include "bindings.hpp"
#include "rcbf/version.hpp"

namespace py = pybind11;

namespace {

py::module_ submodule(py::module_& parent, const char* name, const char* doc) {
  py::module_ sub = parent.def_submodule(name, doc);
  py::module_::import("sys").attr("modules")[("rcbf." + std::string(name)).c_str()] = sub;
  return sub;
}

}  // namespace

PYBIND11_MODULE(rcbf, m) {
  m.doc() = "rcbf: robust CBF-CLF-QP control of hybrid systems (Nguyen & Sreenath, ACC 2016) and RABBIT walking";
  m.attr("__version__") = rcbf::kVersion;
  m.attr("git_describe") = rcbf::kGitDescribe;
  m.attr("source_dir") = RCBF_SOURCE_DIR;
  py::module_ qp = submodule(m, "qp", "Dense convex QP: Problem / Settings / Result / Status and solve()");
  py::module_ model = submodule(m, "model", "Planar rigid-body dynamics and the biped model file");
  py::module_ control = submodule(m, "control", "CLF-QP / CBF-CLF-QP controllers for any control-affine system");
  py::module_ walking = submodule(m, "walking", "RABBIT: stance dynamics, impact map, ground reaction");
  rcbf::python::bindQp(qp);
  rcbf::python::bindModel(model);
  rcbf::python::bindControl(control);
  rcbf::python::bindWalking(walking);
  rcbf::python::bindWalk(walking);
}
