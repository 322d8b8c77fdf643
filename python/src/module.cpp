// The extension module `rcbf`; `import rcbf.qp` etc. work because each submodule is also put in sys.modules.
#include "bindings.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/qp/solver.hpp"
#include "rcbf/version.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <system_error>

namespace py = pybind11;

namespace {

py::module_ submodule(py::module_& parent, const char* name, const char* doc) {
  py::module_ sub = parent.def_submodule(name, doc);
  py::module_::import("sys").attr("modules")[("rcbf." + std::string(name)).c_str()] = sub;
  return sub;
}

// The data folder: RCBF_DATA_DIR if set, else the source checkout the module was built in, found above the
// module's own file (build/python/rcbf*.so -> the checkout), else the folder named in rcbf.data_dir beside it (an
// install); set_data_root() changes it.
void setDataRootFromModule() {
  const char* env = std::getenv("RCBF_DATA_DIR");
  if (rcbf::setDataRootFromSetting(env ? env : "", "RCBF_DATA_DIR")) return;
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&setDataRootFromModule), &info) == 0 || info.dli_fname == nullptr) return;
  const std::filesystem::path dir = std::filesystem::path(info.dli_fname).parent_path();
  if (const auto root = rcbf::findDataRoot(dir)) {
    rcbf::setDataRoot(*root);
    return;
  }
  // Installed into site-packages by `cmake --install` (cmake/install.cmake): rcbf.data_dir beside it names the data.
  std::ifstream file(dir / "rcbf.data_dir");
  std::string line;
  if (std::getline(file, line) && std::filesystem::is_directory(line)) rcbf::setDataRoot(line);
}

// The QP kernel of every solver made with Kernel.AUTO (qp::setDefaultKernel): RCBF_QP_KERNEL = auto, generic or
// avx2-fma, as for the CLI; any other value (or avx2-fma on a CPU without it) fails the import with one line.
void setQpKernelFromEnvironment() {
  const char* env = std::getenv("RCBF_QP_KERNEL");
  if (env == nullptr || *env == '\0') return;
  const std::optional<rcbf::qp::Kernel> kernel = rcbf::qp::parseKernel(env);
  if (!kernel || !rcbf::qp::kernelAvailable(*kernel))
    throw rcbf::InputError(std::string("RCBF_QP_KERNEL: expected auto, generic or avx2-fma (one this CPU has), got '") +
                           env + "'");
  rcbf::qp::setDefaultKernel(*kernel);
}

}  // namespace

PYBIND11_MODULE(rcbf, m) {
  m.doc() = "rcbf: robust CBF-CLF-QP control of hybrid systems (Nguyen & Sreenath, ACC 2016) and RABBIT walking";
  m.attr("__version__") = rcbf::kVersion;
  m.attr("git_describe") = rcbf::kGitDescribe;
  setDataRootFromModule();
  setQpKernelFromEnvironment();
  m.def("data_root", [] { return rcbf::dataRoot().string(); },
        "the data folder (models/, gaits/, config/): RCBF_DATA_DIR, or the checkout the module was built in");
  m.def("set_data_root", [](const std::string& p) { rcbf::setDataRoot(p); }, py::arg("path"),
        "sets the data folder relative data paths are resolved against");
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
