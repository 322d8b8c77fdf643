#pragma once
// The pybind11 module `rcbf`: one function per C++ layer fills its submodule (rcbf.qp, rcbf.model, ...).
#include <pybind11/pybind11.h>

namespace rcbf::python {

void bindQp(pybind11::module_& m);
void bindModel(pybind11::module_& m);
void bindControl(pybind11::module_& m);
void bindWalking(pybind11::module_& m);
void bindWalk(pybind11::module_& m);  // the experiment part of rcbf.walking (bind_walk.cpp)

}  // namespace rcbf::python
