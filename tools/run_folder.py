"""The profiles of one `ver run` folder, checked as `ver shock` checks them
(driver_stub/hydro/output/run_folder.cpp): summary.json exists and every profile_NNNN.csv carries its
run id ("# run_id ID; ..." in the CSV head) and is listed in it. A folder mixing two runs is
refused with the file that does not belong."""
import glob
import json
import os
import re


class RunFolderError(Exception):
    pass


def csv_run_id(path):
    """The run id in the '#' head of a profile or tracer CSV ('' when none)."""
    with open(path) as f:
        for _ in range(4):
            line = f.readline()
            if not line.startswith("#"):
                break
            m = re.match(r"# run_id ([^;\s]+)", line)
            if m:
                return m.group(1)
    return ""


def checked_profiles(run_dir):
    """The sorted profile paths of run_dir; raises RunFolderError for a mixed folder."""
    summary = os.path.join(run_dir, "summary.json")
    if not os.path.exists(summary):
        raise RunFolderError(f"{run_dir}: no summary.json: cannot tell which run the profiles "
                             "belong to")
    with open(summary) as f:
        s = json.load(f)
    run_id = s.get("run_id")
    if not run_id:
        raise RunFolderError(f"{summary}: no run_id (written by an older ver?): run the deck again")
    listed = {p.get("file") for p in s.get("profiles", [])}
    paths = sorted(glob.glob(os.path.join(run_dir, "profile_*.csv")))
    for p in paths:
        pid = csv_run_id(p)
        if pid != run_id:
            raise RunFolderError(f"{p}: belongs to {'run ' + pid if pid else 'no run'} while "
                                 f"summary.json is run {run_id}: the folder mixes two runs")
        if os.path.basename(p) not in listed:
            raise RunFolderError(f"{p}: not listed in summary.json (run {run_id})")
    return paths


def read_profile(path):
    """(t in s, {column: [floats]}) of a profile CSV; the '#' head lines are skipped."""
    import csv
    with open(path) as f:
        head = f.readline()
        t = float(re.search(r"t = ([^ ]+) s", head).group(1))
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    cols = {k: [float(r[k]) for r in rows] for k in rows[0]}
    return t, cols
