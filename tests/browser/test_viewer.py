"""`meshspline view` in a real browser: Debian's chromium, headless, opens the page of the G2
surface of spot_quadrangulated (Keenan Crane's Spot, corpus/real) from a file URL, and its
screenshots in shaded, zebra and mean-curvature mode are checked: the first frame drawn, no
console error, the model not blank, black and white stripes alternating across it, the colour
bar drawn in the curvature map only. Run by ctest with MESHSPLINE_CLI and MESHSPLINE_SOURCE_DIR;
the page and the screenshots are kept in VIEWER_TEST_DIR (the build folder's viewer-test/)."""

import os
import pathlib
import subprocess
import unittest

from PIL import Image

CLI = os.environ["MESHSPLINE_CLI"]
SOURCE = pathlib.Path(os.environ["MESHSPLINE_SOURCE_DIR"])
OUT = pathlib.Path(os.environ["VIEWER_TEST_DIR"])
MESH = SOURCE / "corpus" / "real" / "spot_quadrangulated.obj"
BACKGROUND = (169, 180, 196)  # the page's clear colour
SIZE = (900, 700)


def chromium(*arguments):
    return subprocess.run(
        ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--enable-logging=stderr", "--v=0",
         f"--window-size={SIZE[0]},{SIZE[1]}", "--virtual-time-budget=20000", *arguments],
        capture_output=True, text=True, timeout=300)


def page_messages(run):
    """The page's console messages; the WebGL implementation's own performance notes (on reading
    pixels back, which the software renderer does for every frame) are not the page's."""
    return [line for line in run.stderr.splitlines()
            if "CONSOLE" in line and "GL Driver Message (OpenGL, Performance" not in line]


class ViewerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        OUT.mkdir(parents=True, exist_ok=True)
        result = OUT / "spot.msp"
        subprocess.run([CLI, "build", str(MESH), "--method", "g2", "-o", str(result)], check=True,
                       capture_output=True)
        cls.page = OUT / "spot.html"
        subprocess.run([CLI, "view", str(result), "--mesh", str(MESH), "-o", str(cls.page)],
                       check=True, capture_output=True)

    def screenshot(self, name, fragment):
        path = OUT / f"viewer_{name}.png"
        run = chromium(f"--screenshot={path}", f"{self.page.as_uri()}#{fragment}")
        self.assertEqual(page_messages(run), [])
        self.assertTrue(path.exists(), run.stderr[-2000:])
        return Image.open(path).convert("RGB")

    def model_pixels(self, image):
        """The pixels of the model: not the background, outside the control boxes."""
        width, height = image.size
        pixels = image.load()
        return [pixels[x, y] for x in range(400, width - 140) for y in range(60, height - 60)
                if max(abs(a - b) for a, b in zip(pixels[x, y], BACKGROUND)) > 12]

    def test_page_draws_its_first_frame_without_errors(self):
        run = chromium("--dump-dom", self.page.as_uri())
        self.assertIn('data-ready="1"', run.stdout)
        self.assertNotIn("data-error", run.stdout)
        self.assertEqual(page_messages(run), [])
        self.assertIn("<title>meshspline viewer - spot.msp</title>", run.stdout)

    def test_shaded_is_not_blank(self):
        image = self.screenshot("shaded", "mode=shaded")
        model = self.model_pixels(image)
        self.assertGreater(len(model), 40000)
        grey = [sum(p) / 3 for p in model]
        mean = sum(grey) / len(grey)
        self.assertGreater((sum((g - mean) ** 2 for g in grey) / len(grey)) ** 0.5, 8)
        self.assertFalse(self.bar_drawn(image))

    def test_zebra_has_stripes(self):
        image = self.screenshot("zebra", "mode=zebra&stripes=16")
        model = self.model_pixels(image)
        black = sum(1 for p in model if max(p) < 40)
        white = sum(1 for p in model if min(p) > 215)
        self.assertGreater(black, 0.2 * len(model))
        self.assertGreater(white, 0.2 * len(model))
        # Along the middle row, black and white alternate many times across the model.
        pixels, y = image.load(), image.size[1] // 2
        row = ["b" if max(pixels[x, y]) < 40 else "w" if min(pixels[x, y]) > 215 else ""
               for x in range(image.size[0])]
        changes = sum(1 for a, b in zip(row, row[1:]) if a and b and a != b)
        self.assertGreaterEqual(changes, 6)

    def test_reflection_lines_in_world_directions_seen_from_above(self):
        """Seen from straight above (elevation 90, where the camera's up is the screen's), the
        reflection lines along the model's x axis still stripe the model."""
        image = self.screenshot("reflection", "mode=reflection&direction=world&view=30,90")
        model = self.model_pixels(image)
        self.assertGreater(len(model), 20000)
        black = sum(1 for p in model if max(p) < 40)
        white = sum(1 for p in model if min(p) > 215)
        self.assertGreater(black, 0.1 * len(model))
        self.assertGreater(white, 0.1 * len(model))

    def bar_drawn(self, image):
        pixels = image.load()
        box = [pixels[x, y] for x in range(image.size[0] - 130, image.size[0])
               for y in range(0, 320)]
        red = sum(1 for r, g, b in box if r > 220 and g < 60 and b < 60)
        blue = sum(1 for r, g, b in box if b > 220 and r < 60 and g < 60)
        return red > 50 and blue > 50

    def test_curvature_map_draws_its_colour_bar(self):
        image = self.screenshot("mean", "mode=mean&edges=1")
        self.assertTrue(self.bar_drawn(image))
        model = self.model_pixels(image)
        green = sum(1 for r, g, b in model if g > 200 and r < 120 and b < 120)
        self.assertGreater(green, 0.1 * len(model))


if __name__ == "__main__":
    unittest.main()
