#pragma once
// The data folder: where the data files of the repository live (models/, gaits/, config/, python/plots/), and
// against which a relative data path (the default model and gait, a config's model, gait and bounds files) is
// resolved. The one resolver of the library: the CLI sets it from its own location, the test programs to the
// source folder, the Python module from its own location; the CLI and the Python module let the environment
// variable RCBF_DATA_DIR override their choice (the library itself reads no environment variable).
#include <filesystem>
#include <optional>
#include <string>

namespace rcbf {

// Sets the data folder. Throws rcbf::InputError if it is not a folder. Call it before any thread reads it.
void setDataRoot(const std::filesystem::path& root);

// What dataRoot() throws (one rcbf::InputError line) while no folder is set; the default names RCBF_DATA_DIR. The
// CLI and the Python module set it when RCBF_DATA_DIR names no folder. Call it before any thread reads the root.
void setNoDataRootMessage(const std::string& message);
// A data folder named by the caller's setting `source` (e.g. the environment variable RCBF_DATA_DIR, read by the CLI
// or the Python module): empty, returns false and changes nothing; an existing folder, sets it; anything else keeps
// none and makes "SOURCE: expected an existing folder, got VALUE" the message of the first dataRoot(). Returns true
// when a value was given.
bool setDataRootFromSetting(const std::string& value, const std::string& source);

// The data folder setDataRoot set. Throws rcbf::InputError (setNoDataRootMessage's line, by default "no data
// folder: ...") when none is set.
std::filesystem::path dataRoot();

// The nearest folder at or above `start` that holds models/rabbit.yaml and config/experiment.yaml (the data
// folder of a source checkout, found from a program or module built inside it), or whose share/rcbf does (an
// install: PREFIX/bin/rcbf finds PREFIX/share/rcbf), or nothing.
std::optional<std::filesystem::path> findDataRoot(const std::filesystem::path& start);

// The data folder's file `relative` (e.g. "models/rabbit.yaml"), whether or not it exists.
std::string dataPath(const std::string& relative);

// A data file given by the user or a config: `path` itself when absolute or when it exists relative to the current
// folder, else dataPath(path). Throws rcbf::InputError naming `path`, the current folder and the data folder
// when the file is in neither (or, for a relative path, when there is no data folder).
std::string resolveDataPath(const std::string& path);

}  // namespace rcbf
