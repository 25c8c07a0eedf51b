"""The criteria as a reader gets them in report.md and report.html (issue 24).

usage: criteria.py PITCHX WORKDIR

Makes a short run (paper-knm, 4 s: every criterion passes) and a compare of its traces with a
peak tolerance of 1e-6 (the two peak criteria fail), and checks each page's criteria against
its report.json (the numbers outside readers use, which the pages must not contradict):

  names     no criterion is named by its identifiers ("theta_ddot_rad_s2 rms_rel"), in the
            table, the verdict or the banner; each row names its channel's symbol (θ̈, θ);
  percent   a peak, RMS, NRMSE or tube row prints measured and allowed in %, 100 x the JSON's;
  floor     a ride gate's allowed cell also prints its absolute floor and unit, the JSON's;
            a band row in dB;
  margin    a margin column holds report.json's margin (3 significant digits);
  corr      a correlation below 1 is never printed as 1 (nor 1.000000);
  failing   every failing row gives its reason; the failing criteria are a list (md "- ",
            html <ul class="fail">), one item each; the compare banner names how many fail
            and each by name;
  outcome   the verdict sentences are told apart by a class and a word, not colour alone
            (class="outcome pass" with PASS, class="outcome fail" with FAIL);
  labels    no table cell of the run's pages names a quantity by an internal label
            (theta_ddot, theta'', |theta...|), and the run summary's rows carry their units
            (the compare page's channel table keeps the file's column names).

Exit 0 when every check holds, 1 with each failure on a line, 77 when pitchx is missing.
"""
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys

IDENT = re.compile(r"\b[a-z_]+_(rad|rad_s2|rad_s|m_s2|N|Nm|m)\s+(peak_abs_rel|rms_rel|nrmse|corr|"
                   r"tube_outside_frac|band_level_dB)\b")


class Page(html.parser.HTMLParser):
    """the tables (caption, header, rows), the <ul class="fail"> items, the outcome
    paragraphs and the verdict banner of a report.html"""

    def __init__(self, src):
        super().__init__(convert_charrefs=True)
        self.tables, self.fails, self.outcomes, self.banner = [], [], [], None
        self.stack, self.text, self.cls = [], "", ""
        self.feed(src)

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self.stack.append((tag, a.get("class", "")))
        if tag == "table":
            self.tables.append({"caption": "", "rows": []})
        if tag == "tr":
            self.tables[-1]["rows"].append([])
        self.text = "" if tag in ("td", "th", "li", "p", "caption", "div") else self.text

    def handle_data(self, d):
        self.text += d

    def handle_endtag(self, tag):
        t, cls = self.stack.pop() if self.stack else ("", "")
        s = self.text.strip()
        if tag in ("td", "th") and self.tables and self.tables[-1]["rows"]:
            self.tables[-1]["rows"][-1].append((s, cls))
        elif tag == "caption":
            self.tables[-1]["caption"] = s
        elif tag == "li" and any(c == "fail" and g == "ul" for g, c in self.stack):
            self.fails.append(s)
        elif tag == "p" and cls.startswith("outcome"):
            self.outcomes.append((cls, s))
        elif tag == "div" and cls.startswith("verdict") and self.banner is None:
            self.banner = s


def md_table(md, first):
    """the rows of the markdown table whose header starts with first"""
    lines = md.splitlines()
    for i, l in enumerate(lines):
        if l.startswith("| " + first + " |"):
            rows = []
            for m in lines[i + 2:]:
                if not m.startswith("|"):
                    break
                rows.append([c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", m)[1:-1]])
            return [c.strip() for c in l.split("|")[1:-1]], rows
    return None, []


def num(s):
    m = re.search(r"[-+]?\d[\d.]*(e[-+]?\d+)?", s)
    return float(m.group(0)) if m else None


def check_rows(where, header, rows, crit, bad):
    """rows (lists of cell texts) against report.json's criteria, in order"""
    if not header or "margin" not in " ".join(header).lower():
        bad.append(f"{where}: no margin column in the criteria table {header}")
        return
    col = {h.split(" ")[0]: i for i, h in enumerate(header)}
    if len(rows) != len(crit):
        bad.append(f"{where}: {len(rows)} criteria rows, report.json has {len(crit)}")
        return
    for row, c in zip(rows, crit):
        name, meas, allow, marg = row[0], row[col["measured"]], row[col["allowed"]], row[col["margin"]]
        if IDENT.search(" ".join(row)) or re.search(rf"\b{c['name']}\b", name):
            bad.append(f"{where}: names: row '{name}' uses identifiers")
        sym = {"theta_ddot_rad_s2": "θ̈", "theta_rad": "θ"}.get(c["channel"])
        if sym and not c["name"].startswith("ride_") and sym not in name:
            bad.append(f"{where}: names: row '{name}' does not name {sym}")
        if c.get("abs_floor") is not None:  # a ride gate: "±0.66 % or ±1.67e-06 W"
            pct, _, flo = allow.partition(" or ")
            want = f"{c['abs_floor_unit']}"
            if not flo.endswith(" " + want) or num(flo) is None or \
                    abs(num(flo) - c["abs_floor"]) > 0.006 * c["abs_floor"]:
                bad.append(f"{where}: floor: row '{name}' allows '{allow}', JSON floor "
                           f"{c['abs_floor']} {want}")
            allow = pct
        if c["kind"] in ("peak", "rms", "nrmse", "tube") and not c["name"].startswith("ride_same"):
            if not (meas.endswith("%") and allow.endswith("%")):
                bad.append(f"{where}: percent: row '{name}' prints '{meas}' against '{allow}'")
            elif abs(num(meas) - 100 * c["measured"]) > 0.006 * abs(100 * c["measured"]) + 1e-12:
                bad.append(f"{where}: percent: row '{name}' measured {meas}, JSON {c['measured']}")
        if c["kind"] == "band" and not meas.endswith("dB"):
            bad.append(f"{where}: percent: band row '{name}' prints '{meas}' without dB")
        if c["kind"] == "corr" and c["measured"] < 1 and num(meas) is not None and num(meas) >= 1:
            bad.append(f"{where}: corr: correlation {c['measured']} printed '{meas}'")
        if c["margin"] is not None and (num(marg) is None or
                                        abs(num(marg) - c["margin"]) > 0.006 * c["margin"]):
            bad.append(f"{where}: margin: row '{name}' margin '{marg}', JSON {c['margin']}")
        why = row[col["why"]] if "why" in col else ""
        if not c["passed"] and not why:
            bad.append(f"{where}: failing: failing row '{name}' gives no reason")


LABEL = re.compile(r"theta_ddot|theta''|\|theta")


def check_labels(where, tables, bad):
    """tables: lists of rows of cell texts"""
    for rows in tables:
        for row in rows:
            for cell in row:
                if LABEL.search(cell):
                    bad.append(f"{where}: labels: cell '{cell}' uses an internal label")


def check(dirname, bad, banner_names, labels=False):
    rep = json.load(open(os.path.join(dirname, "report.json")))
    crit = rep["comparison"]["criteria"]
    failing = [c for c in crit if not c["passed"]]
    md = open(os.path.join(dirname, "report.md"), encoding="utf-8").read()
    header, rows = md_table(md, "criterion")
    check_rows(dirname + "/report.md", header, rows, crit, bad)
    listed = re.findall(r"^- (.*)$", md.split("**FAIL**")[-1], re.M) if failing else []
    if failing and len(listed) != len(failing):
        bad.append(f"{dirname}/report.md: failing: {len(listed)} list items, {len(failing)} fail")
    if IDENT.search(md.split("| criterion |")[-1]):
        bad.append(f"{dirname}/report.md: names: identifiers after the criteria table")
    page = Page(open(os.path.join(dirname, "report.html"), encoding="utf-8").read())
    if labels:
        check_labels(dirname + "/report.html", [[[c for c, _ in r] for r in t["rows"]]
                                                for t in page.tables], bad)
        check_labels(dirname + "/report.md", [[l.split("|") for l in md.splitlines()
                                               if l.startswith("|")]], bad)
    quantities = [r[0][0] for t in page.tables for r in t["rows"][1:]
                  if t["rows"] and t["rows"][0] and t["rows"][0][0][0] == "quantity"]
    if quantities and not all(q.endswith("(rad/s²)") for q in quantities):
        bad.append(f"{dirname}/report.html: labels: summary rows {quantities} without units")
    tab = [t for t in page.tables if t["caption"] == "Criteria"]
    if not tab:
        bad.append(f"{dirname}/report.html: no Criteria table")
    else:
        hdr = [c for c, _ in tab[0]["rows"][0]]
        check_rows(dirname + "/report.html", hdr, [[c for c, _ in r] for r in tab[0]["rows"][1:]],
                   crit, bad)
    if len(page.fails) != len(failing):
        bad.append(f"{dirname}/report.html: failing: {len(page.fails)} <li>, {len(failing)} fail")
    want = ("outcome fail", "FAIL") if failing else ("outcome pass", "PASS")
    if not any(c == want[0] and s.startswith(want[1]) for c, s in page.outcomes):
        bad.append(f"{dirname}/report.html: outcome: no <p class='{want[0]}'> led by {want[1]}")
    if banner_names:
        b = page.banner or ""
        if f"{len(failing)} of {len(crit)} criteria fail" not in b or IDENT.search(b):
            bad.append(f"{dirname}/report.html: failing: banner '{b}'")
        for c, row in zip(crit, tab[0]["rows"][1:] if tab else []):
            if not c["passed"] and row[0][0] not in b:
                bad.append(f"{dirname}/report.html: failing: banner does not name '{row[0][0]}'")


def main():
    pitchx, work = sys.argv[1], sys.argv[2]
    if not os.access(pitchx, os.X_OK):
        print("criteria: pitchx missing: skipped")
        return 77
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run = os.path.join(work, "run")
    r = subprocess.run([pitchx, "run", "paper-knm", "--set", "run.duration_s=4", "--out", run,
                        "--deterministic"], capture_output=True, text=True)
    if r.returncode != 0:
        print(f"criteria: pitchx run: exit {r.returncode}: {r.stderr[-300:]}")
        return 1
    cmp = os.path.join(work, "compare")
    r = subprocess.run([pitchx, "compare", os.path.join(run, "analytic.csv"),
                        os.path.join(run, "ode.csv"), "--peak-tol", "1e-6", "--out", cmp,
                        "--deterministic"], capture_output=True, text=True)
    if r.returncode != 1:
        print(f"criteria: pitchx compare: exit {r.returncode}, expected 1: {r.stderr[-300:]}")
        return 1
    bad = []
    check(run, bad, False, True)
    check(cmp, bad, True)
    for b in bad:
        print("FAIL", b)
    print(f"criteria: {len(bad)} failed checks")
    shutil.rmtree(work, ignore_errors=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
