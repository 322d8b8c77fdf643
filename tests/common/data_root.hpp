#pragma once
// The data folder of the test programs: the source folder (RCBF_SOURCE_DIR, given by CMake), set before main().
// Included by every test file that reads a data file (the default model or gait, config/, gaits/).
#include "rcbf/core/data_root.hpp"

namespace rcbf::testing {

inline const bool kDataRootSet = (rcbf::setDataRoot(RCBF_SOURCE_DIR), true);

}  // namespace rcbf::testing
