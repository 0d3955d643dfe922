"""report.html as an operator sees it, in headless Chromium (Debian's chromium): no word in a
table broken across lines (hashes and paths, class "long", may break anywhere; hyphens and
slashes are break points) at a laptop's and a narrow window's width, no network URL, and the
synthetic-forecast banner when export.json says the forecast is synthetic. Writes a screenshot
beside the report (report-screenshot.png). Usage: check_report.py WORK_DIR (exit 1 naming
each failure)."""
import json
import os
import re
import subprocess
import sys
import tempfile

CHECK_WORDS = """<script>
window.addEventListener('load', () => {
  const broken = [];
  for (const cell of document.querySelectorAll('td, th')) {
    if (cell.classList.contains('long')) continue;
    const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const words = /[^\\s\\-\\/]+/g;
      for (let m = words.exec(n.data); m; m = words.exec(n.data)) {
        const r = document.createRange();
        r.setStart(n, m.index);
        r.setEnd(n, m.index + m[0].length);
        const lines = new Set(Array.from(r.getClientRects()).filter(x => x.width > 0).map(x => Math.round(x.top)));
        if (lines.size > 1) broken.push(m[0]);
      }
    }
  }
  const out = document.createElement('pre');
  out.id = 'broken-words';
  out.textContent = JSON.stringify(broken);
  document.body.appendChild(out);
});
</script>"""

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, file=sys.stderr)
    if not ok:
        failures.append(what)


def chromium(*args):
    with tempfile.TemporaryDirectory() as profile:
        return subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                               "--user-data-dir=" + profile, "--virtual-time-budget=5000"] + list(args),
                              capture_output=True, text=True, timeout=120)


def main():
    work = os.path.abspath(sys.argv[1])
    path = os.path.join(work, "report.html")
    html = open(path).read()
    check(re.search(r"(https?|ftp)://", html) is None, "no network URL in report.html")
    check(re.search(r"""(src|href)=['"]?//""", html) is None, "no protocol-relative URL in report.html")
    with open(os.path.join(work, "export.json")) as f:
        synthetic = json.load(f).get("provenance", {}).get("SYNTHETIC_FORECAST") == "YES"
    if synthetic:
        check("class=synthetic" in html and "SYNTHETIC FORECAST" in html, "the synthetic-forecast banner")
    probe = os.path.join(work, ".layout-check.html")
    with open(probe, "w") as f:
        f.write(html.replace("</body>", CHECK_WORDS + "</body>"))
    try:
        for width in (1200, 800):
            dom = chromium("--window-size=%d,2000" % width, "--dump-dom", "file://" + probe).stdout
            m = re.search(r"<pre id=\"broken-words\">(.*?)</pre>", dom, re.S)
            check(m is not None, "Chromium laid the report out at %d px" % width)
            if m:
                broken = json.loads(m.group(1).replace("&quot;", '"'))
                check(not broken, "no word broken across lines at %d px (%s)" % (width, ", ".join(broken[:8])))
    finally:
        os.remove(probe)
    shot = os.path.join(work, "report-screenshot.png")
    r = chromium("--window-size=1200,2400", "--screenshot=" + shot, "file://" + path)
    check(r.returncode == 0 and os.path.getsize(shot) > 10000, "screenshot %s" % shot)
    print("%d checks failed" % len(failures) if failures else "all checks passed", file=sys.stderr)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
