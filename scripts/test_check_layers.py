"""scripts/check-layers must fail where it should: each case copies the repository's sources and the layer table
into a temp folder, breaks one thing and expects exit 1 and a line naming the fault (and exit 0 unbroken)."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, ".."))
SCRIPT = os.path.join(HERE, "check-layers")
COPIED = ("include", "src", "tests", "apps", "python/src", "bench", "cmake/layers.txt", "DEVELOPERS.md")


class CheckLayersFails(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="check-layers-")
        for p in COPIED:
            src, dst = os.path.join(REPO, p), os.path.join(self.tmp, p)
            os.makedirs(os.path.dirname(dst), exist_ok=True)
            (shutil.copytree if os.path.isdir(src) else shutil.copy)(src, dst)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def run_script(self, *args):
        r = subprocess.run([sys.executable, SCRIPT, "--root", self.tmp, *args], capture_output=True, text=True)
        return r.returncode, r.stdout + r.stderr

    def edit(self, rel, old, new):
        path = os.path.join(self.tmp, rel)
        with open(path) as f:
            text = f.read()
        self.assertIn(old, text, rel)
        with open(path, "w") as f:
            f.write(text.replace(old, new, 1))

    def append(self, rel, text):
        with open(os.path.join(self.tmp, rel), "a") as f:
            f.write(text)

    def expect_failure(self, pattern, *args):
        rc, out = self.run_script(*args)
        self.assertEqual(rc, 1, out)
        self.assertRegex(out, pattern)

    def test_the_unbroken_copy_passes(self):
        rc, out = self.run_script("--docs", os.path.join(self.tmp, "DEVELOPERS.md"))
        self.assertEqual(rc, 0, out)

    def test_an_include_of_a_higher_layer_fails(self):
        # model (layer 2) including the control layer
        self.append("src/model/planar.cpp", '\n#include "rcbf/control/controller.hpp"\n')
        self.expect_failure(r"src/model/planar\.cpp: includes rcbf/control/controller\.hpp of control, which model "
                            r"may not include")

    def test_an_include_of_a_sibling_sub_layer_not_listed_fails(self):
        # the robot sub-layer including the gait sub-layer above it
        self.append("include/rcbf/walking/robot/contact.hpp", '\n#include "rcbf/walking/gait/bezier.hpp"\n')
        self.expect_failure(r"contact\.hpp: includes rcbf/walking/gait/bezier\.hpp of walking_gait")

    def test_an_include_into_each_walking_room_from_below_fails(self):
        # The rooms of the walking experiment, each including a room above it: one finding each.
        cases = [
            ("src/walking/stance/footstep_barriers.cpp", "rcbf/walking/plant/terrain.hpp", "walking_plant",
             "walking_stance"),
            ("src/walking/plant/terrain.cpp", "rcbf/walking/config/experiment_config.hpp", "walking_config",
             "walking_plant"),
            ("src/walking/config/uncertainty_set.cpp", "rcbf/walking/walk/walk.hpp", "walking_walk", "walking_config"),
            ("src/walking/walk/walk_monitor.cpp", "rcbf/walking/bounds/bounds_estimate.hpp", "walking_bounds",
             "walking_walk"),
            ("src/walking/bounds/bounds_coverage.cpp", "rcbf/walking/batch/campaign.hpp", "walking_batch",
             "walking_bounds"),
        ]
        for path, header, room, user in cases:
            with self.subTest(room=room):
                self.tearDown()
                self.setUp()
                self.append(path, f'\n#include "{header}"\n')
                self.expect_failure(re.escape(f"{os.path.basename(path)}: includes {header} of {room}, which {user} "
                                              "may not include"))

    def test_a_test_program_including_a_layer_it_does_not_link_fails(self):
        self.append("tests/qp/test_qp_warm.cpp", '\n#include "rcbf/walking/plant/mujoco_model.hpp"\n')
        self.expect_failure(r"test_qp_warm\.cpp: includes rcbf/walking/plant/mujoco_model\.hpp of walking_plant, "
                            r"which test_qp may not include")

    def test_a_private_header_of_another_layer_fails(self):
        self.append("src/walking/gait/phase.cpp", '\n#include "../robot/rabbit_internal.hpp"\n')
        self.expect_failure(r"phase\.cpp: includes \.\./robot/rabbit_internal\.hpp, a private file of walking_robot")

    def test_a_declared_dependency_that_nothing_includes_fails(self):
        # hybrid declared on model, as CMakeLists.txt once did
        self.edit("cmake/layers.txt", "lib  hybrid                      hybrid                       -  ",
                  "lib  hybrid                      hybrid                       model  ")
        self.expect_failure(r"hybrid declares model but none of its files includes it")

    def test_a_dependency_on_a_lower_row_fails(self):
        # a cycle: model on control (the include added too, so only the order is wrong)
        self.edit("cmake/layers.txt", "lib  model                       model                        -  ",
                  "lib  model                       model                        control  ")
        self.append("src/model/planar.cpp", '\n#include "rcbf/control/system.hpp"\n')
        self.expect_failure(r"model depends on control, a row below it")

    def test_an_undeclared_external_library_fails(self):
        self.append("src/model/planar.cpp", "\n#include <yaml-cpp/yaml.h>\n")
        self.expect_failure(r"planar\.cpp: includes <yaml-cpp/yaml\.h> of yaml-cpp, which neither model nor its "
                            r"dependencies declare")

    def test_a_file_outside_every_row_fails(self):
        os.makedirs(os.path.join(self.tmp, "src", "stray"))
        with open(os.path.join(self.tmp, "src", "stray", "x.cpp"), "w") as f:
            f.write("int x;\n")
        self.expect_failure(r"src/stray/x\.cpp: belongs to no row")

    def declared_lines(self):
        """What CMake would declare if every row linked exactly what the table lists ("target: lib lib ...")."""
        lines = []
        with open(os.path.join(self.tmp, "cmake", "layers.txt")) as f:
            for line in f:
                cols = line.split("#", 1)[0].split()
                if len(cols) == 5 and cols[0] in ("lib", "test", "exe"):
                    name = "rcbf_" + cols[1] if cols[0] == "lib" else cols[1]
                    deps = [] if cols[3] == "-" else ["rcbf_" + d for d in cols[3].split(",")]
                    lines.append(f"{name}: {' '.join(deps)}\n")
        return lines

    def test_cmake_linking_a_target_the_table_does_not_list_fails(self):
        declared = os.path.join(self.tmp, "declared.txt")
        with open(declared, "w") as f:
            f.writelines(self.declared_lines())
        rc, out = self.run_script("--declared", declared)
        self.assertEqual(rc, 0, out)
        # test_qp linking the walking layer through a hand-written target_link_libraries
        text = open(declared).read()
        text = re.sub(r"^test_qp: (.*)$", r"test_qp: \1 rcbf_walking_batch", text, flags=re.M)
        with open(declared, "w") as f:
            f.write(text)
        self.expect_failure(r"test_qp links rcbf_walking_batch, which the table does not list", "--declared",
                            declared)

    def test_a_row_left_out_by_the_configuration_passes_and_a_missing_one_fails(self):
        declared = os.path.join(self.tmp, "declared.txt")
        # test_qp not built (RCBF_BUILD_TESTS off, as the sanitizer builds leave out the benchmarks and Python)
        kept = [l for l in self.declared_lines() if not l.startswith("test_qp:")]
        with open(declared, "w") as f:
            f.writelines(kept + ["not built: test_qp\n"])
        rc, out = self.run_script("--declared", declared)
        self.assertEqual(rc, 0, out)
        with open(declared, "w") as f:
            f.writelines(kept)
        self.expect_failure(r"no target test_qp \(a row of the table with no CMake target\)", "--declared", declared)

    def test_a_document_with_a_stale_table_fails(self):
        self.edit("DEVELOPERS.md", "| lib | `rcbf_qp` |", "| lib | `rcbf_qp_old` |")
        self.expect_failure(r"DEVELOPERS\.md: the layer table differs", "--docs",
                            os.path.join(self.tmp, "DEVELOPERS.md"))


if __name__ == "__main__":
    unittest.main()
