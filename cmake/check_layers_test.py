#!/usr/bin/env python3
"""The layer check on small made-up trees: it passes a clean one and fails, naming
the file and line, on each kind of wrong include and on a cycle in the table."""
import contextlib
import io
import sys
import tempfile
import types
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
import check_layers  # noqa: E402  (its main() in this process: a python3 start per case cost 0.2 s)

TABLE = """# layer folder public: ... private: ...
core src/core standard-only public:  private: 
model src/model standard-only public: core private: 
render src/render public: model private: core
styles styles public: model private: 
"""


class CheckLayersTest(unittest.TestCase):
    def tree(self, files, table=TABLE):
        root = Path(self.enterContext(tempfile.TemporaryDirectory()))
        (root / "layers.txt").write_text(table)
        for path, text in files.items():
            (root / path).parent.mkdir(parents=True, exist_ok=True)
            (root / path).write_text(text)
        return root

    def run_checker(self, root):
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = check_layers.main(["check_layers.py", str(root / "layers.txt"), str(root)])
        return types.SimpleNamespace(returncode=code, stdout=out.getvalue(), stderr=err.getvalue())

    clean = {
        "src/core/geometry.hpp": "#pragma once\n#include <cmath>\n",
        "src/model/marks.hpp": '#include "core/geometry.hpp"\n',
        "src/render/svg.cpp": '#include "render/svg.hpp"\n#include "model/marks.hpp"\n#include "core/geometry.hpp"\n',
        "src/render/raster.cpp": "#include <opencv2/core.hpp>  // a layer not marked standard-only links libraries\n",
        "styles/dots.cpp": '#include "model/marks.hpp"\n#include "core/geometry.hpp"  // public through model\n',
    }

    def test_a_clean_tree_passes(self):
        result = self.run_checker(self.tree(self.clean))
        self.assertEqual(result.returncode, 0, result.stderr)

    def test_an_include_of_a_layer_not_named_fails(self):
        files = dict(self.clean)
        files["src/render/drawing.cpp"] = '#include <vector>\n\n#include "styles/style.hpp"\n'
        result = self.run_checker(self.tree(files))
        self.assertEqual(result.returncode, 1)
        self.assertIn('src/render/drawing.cpp:3: render includes "styles/style.hpp" of layer styles', result.stderr)

    def test_a_private_dependency_is_not_passed_on(self):
        # styles names model, which passes core on; render's private core is not styles'.
        files = dict(self.clean)
        files["src/render/scene.hpp"] = '#include "core/geometry.hpp"\n'
        files["styles/glyph.cpp"] = '#include "render/scene.hpp"\n'
        result = self.run_checker(self.tree(files))
        self.assertEqual(result.returncode, 1)
        self.assertIn("styles/glyph.cpp:1: styles includes", result.stderr)

    def test_a_library_header_in_the_core_fails(self):
        files = dict(self.clean)
        files["src/core/sampler.cpp"] = "#include <vector>\n#include <opencv2/core.hpp>\n"
        result = self.run_checker(self.tree(files))
        self.assertEqual(result.returncode, 1)
        self.assertIn("src/core/sampler.cpp:2: the core includes <opencv2/core.hpp>", result.stderr)

    def test_a_library_header_in_the_model_fails(self):
        files = dict(self.clean)
        files["src/model/importance_map.hpp"] = '#pragma once\n#include <vector>\n#include <opencv2/core.hpp>\n'
        result = self.run_checker(self.tree(files))
        self.assertEqual(result.returncode, 1)
        self.assertIn("src/model/importance_map.hpp:3: the model includes <opencv2/core.hpp>", result.stderr)

    def test_a_quoted_header_of_no_layer_in_the_model_fails(self):
        files = dict(self.clean)
        files["src/model/drawing.hpp"] = '#include "core/geometry.hpp"\n#include "opencv2/core.hpp"\n'
        result = self.run_checker(self.tree(files))
        self.assertEqual(result.returncode, 1)
        self.assertIn('src/model/drawing.hpp:2: the model includes "opencv2/core.hpp", no layer\'s header', result.stderr)

    def test_the_model_may_not_include_a_higher_layer(self):
        files = dict(self.clean)
        files["src/model/marks.hpp"] = '#include "core/geometry.hpp"\n#include "render/svg.hpp"\n'
        result = self.run_checker(self.tree(files))
        self.assertEqual(result.returncode, 1)
        self.assertIn('src/model/marks.hpp:2: model includes "render/svg.hpp" of layer render', result.stderr)

    def test_a_cycle_in_the_table_fails(self):
        table = TABLE.replace("model src/model standard-only public: core private: ",
                              "model src/model standard-only public: core private: render")
        result = self.run_checker(self.tree(self.clean, table))
        self.assertEqual(result.returncode, 1)
        self.assertIn("a cycle: model -> render -> model", result.stderr)


if __name__ == "__main__":
    unittest.main()
