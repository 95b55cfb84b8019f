#!/usr/bin/env bash
# Builds the documentation site and checks it in a browser: scripts/docs.sh [outdir] (default build/docs).
#
# sphinx-build -W (docs/conf.py runs Doxygen first, docs/Doxyfile; both fail on any warning, an
# undocumented public C++ declaration among them) executes the notebooks and writes the HTML; then headless
# Chromium opens the index, the Python API, the C++ API, two notebook pages and the drawing chapter,
# screenshots each into <outdir>/screenshots/, and fails unless each page has its title, every <img> of it
# loaded (the index at least the README's five pictures, the drawing chapter three, each notebook page one,
# its figure) and its screenshot is not blank.
# Needs `pip install ".[docs]"` in the active Python, and Debian's doxygen and chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:-build/docs}")
# (ipykernel's notice that its kernels talk over local TCP is not a warning of the build; left out)
python -m sphinx -W --keep-going -j 2 -q docs "$out" 2>&1 | { grep -v "Kernel is running over TCP" || true; }

# page:the number of images it must show at least
pages=(index:5 api/python:0 api/cpp:0 notebooks/08_steer:1 notebooks/00_explore:1 drawing:3)
chromium=(chromium --headless --no-sandbox --disable-gpu --allow-file-access-from-files
    --run-all-compositor-stages-before-draw --virtual-time-budget=20000)
# Reads the checking page's report (the DOM on stdin) and the screenshot; prints the verdict.
verdict='
import html, json, re, sys
from PIL import Image

page, least, png = sys.argv[1], int(sys.argv[2]), sys.argv[3]
found = re.search(r"<pre id=\"result\">(\{.*?)</pre>", sys.stdin.read(), re.S)
seen = json.loads(html.unescape(found.group(1))) if found else {"title": "", "images": 0, "broken": []}
title, images, broken = seen["title"], seen["images"], seen["broken"]
gray = Image.open(png).convert("L")
inked = sum(gray.histogram()[:200]) / (gray.width * gray.height)  # share of pixels darker than the paper
problems = [] if found else ["the page did not load"]
problems += [] if title else ["no title (h1)"]
problems += [f"images not loaded: {broken}"] if broken else []
problems += [f"expected at least {least} images"] if images < least else []
problems += ["the screenshot is blank"] if inked < 0.01 else []
print(f"{page}: {title!r}, {images} images, {len(broken)} not loaded, {inked:.1%} of the screenshot inked, {png}")
print("".join(f"  FAIL: {p}\n" for p in problems), end="")
sys.exit(1 if problems else 0)
'
mkdir -p "$out/screenshots"
status=0
for entry in "${pages[@]}"; do
    page=${entry%:*}
    least=${entry#*:}
    name=${page//\//-}
    # The page loads in a frame of a checking page, which reports what it sees (a file:// frame can be read
    # with --allow-file-access-from-files); the virtual time budget lets every image load first.
    check="$out/screenshots/check-$name.html"
    cat >"$check" <<EOF
<!DOCTYPE html><html><body>
<iframe id="page" src="file://$out/$page.html" width="1280" height="900"></iframe>
<pre id="result">not loaded</pre>
<script>
document.getElementById("page").onload = () => {
  const doc = document.getElementById("page").contentDocument;
  const images = [...doc.images];
  const broken = images.filter((i) => !i.complete || i.naturalWidth === 0).map((i) => i.src);
  const h1 = doc.querySelector("h1");
  const title = h1 ? h1.textContent.replace("¶", "").trim() : "";
  document.getElementById("result").textContent = JSON.stringify({title, images: images.length, broken});
};
</script></body></html>
EOF
    "${chromium[@]}" --window-size=1280,4000 --screenshot="$out/screenshots/$name.png" "file://$out/$page.html" \
        >/dev/null 2>&1
    "${chromium[@]}" --dump-dom "file://$check" 2>/dev/null |
        python -c "$verdict" "$page" "$least" "$out/screenshots/$name.png" || status=1
done
exit $status
