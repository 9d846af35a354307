#!/usr/bin/env bash
# Hostile-input sweep of the built dynobs program (issue 12, docs/RELIABILITY-inputs.md).
#
#   scripts/hostile-inputs.sh [--keep] [DYNOBS] [WORK_DIR]
#
# DYNOBS    the program to test (default build/dynobs)
# WORK_DIR  where every input and output goes: an empty or new folder (default: a new mktemp -d
#           folder). What the script wrote there is removed at the end unless --keep. Nothing is
#           written outside it; $HOME is never touched.
#
# It renders one small dataset once (`dynobs sim`, a 1 s, 10 Hz, 320x240 scenario with one
# person), runs the pipeline on it once (the run folder the eval cases score), then, for each
# case of the CASES table below, makes a fresh case folder, mutates ONE thing, runs one dynobs
# command in that folder (relative paths, so messages read the same on every machine) under
# `timeout` and a virtual-memory cap, and classifies the outcome:
#
#   clear error       exit 1 or 2 and the message contains the case's expected text
#                     (the file, field or flag; case-insensitive)
#   accepted (valid)  exit 0 for a case marked =valid (a valid but odd input)
#   HANG              still running after the timeout
#   SLOW (...)        any outcome, but after more than HOSTILE_SLOW seconds
#   OOM               the message reports a failed allocation
#   CRASH             killed by a signal (exit >= 128)
#   exit 0            an invalid input accepted
#   unclear message   exit 1 or 2 but the message does not name the expected thing
#   exit N            any other exit status
#   refused (valid)   an error for a case marked =valid
#   skipped (why)     the case cannot be set up here (root ignores permissions; no python3)
#
# A case may have a post-check (files that must survive); its failure turns the outcome into
# "DATA LOSS (...)". It prints a Markdown table and a count line, and exits 1 when any outcome
# is not "clear error", "accepted (valid)" or "skipped".
#
# Environment: HOSTILE_TIMEOUT (seconds per case, default 120), HOSTILE_MEM_KIB (ulimit -v,
# default 4 GiB), HOSTILE_ONLY (a regular expression: run only the cases whose function name
# matches, e.g. HOSTILE_ONLY='^c_times_'), HOSTILE_SLOW (seconds, default 30: a case that takes
# longer is reported "SLOW (outcome after N s)", a failure: a small input should not cost minutes).
set -u -o pipefail
export LC_ALL=C.UTF-8   # character-wise cuts of messages; the program's own messages are UTF-8

KEEP=0
if [[ "${1:-}" == "--keep" ]]; then KEEP=1; shift; fi
DYNOBS=${1:-build/dynobs}
WORK=${2:-}
TIMEOUT_S=${HOSTILE_TIMEOUT:-120}
MEM_KIB=${HOSTILE_MEM_KIB:-4194304}
SLOW_S=${HOSTILE_SLOW:-30}
ONLY=${HOSTILE_ONLY:-}

# ------------------------------------------------------------------------------------ setup --

die() { echo "hostile-inputs: $*" >&2; exit 2; }

setup_work_dir() {
    [[ -x "$DYNOBS" ]] || die "not an executable: $DYNOBS"
    DYNOBS=$(cd "$(dirname "$DYNOBS")" && pwd)/$(basename "$DYNOBS")
    if [[ -z "$WORK" ]]; then
        WORK=$(mktemp -d "${TMPDIR:-/tmp}/dynobs-hostile.XXXXXX") || die "mktemp failed"
        CREATED_WORK=1
    else
        mkdir -p "$WORK" || die "cannot create $WORK"
        [[ -z "$(ls -A "$WORK")" ]] || die "WORK_DIR $WORK is not empty"
        CREATED_WORK=0
    fi
    WORK=$(cd "$WORK" && pwd)
    BASE=$WORK/base
    mkdir -p "$BASE" "$WORK/cases"
    PYTHON=$(command -v python3 || true)
}

cleanup() {
    # Only this script's own background processes, by their id.
    [[ -n "${BG_PID:-}" ]] && kill "$BG_PID" 2>/dev/null
    if [[ $KEEP -eq 0 && -n "${WORK:-}" && -d "$WORK" ]]; then
        chmod -R u+rwx "$WORK" 2>/dev/null
        if [[ $CREATED_WORK -eq 1 ]]; then rm -rf "$WORK"; else rm -rf "${WORK:?}"/* "${WORK:?}"/.[!.]*; fi
    fi
}

# The scenario every dataset comes from: 1 s at 10 Hz, 320x240, one person crossing.
write_scenario() {
    cat > "$1" <<'EOF'
name: hostile_tiny
duration_s: 1.0
rig: {width: 320, height: 240, hfov_deg: 90, baseline_m: 0.11, frame_rate_hz: 10}
render: {num_threads: 1}
camera:
  path: {waypoints: [[0, 0], [1, 0]], speed_mps: 0.3}
world:
  - {type: room, min: [-2, -3], max: [6, 3]}
agents:
  - type: person
    path: {waypoints: [[3, -2], [3, 2]], speed_mps: 1.0}
EOF
}

# BASE/scenario.yaml, BASE/ds (the dataset, 10 frames) and BASE/run (its run, clouds every 5).
render_base() {
    write_scenario "$BASE/scenario.yaml"
    (cd "$BASE" && "$DYNOBS" sim scenario.yaml --out ds >sim.log 2>&1) ||
        die "the base dataset did not render: $(tail -3 "$BASE/sim.log")"
    (cd "$BASE" && "$DYNOBS" run ds --out run --pictures-every 0 --ply-every 5 >run.log 2>&1) ||
        die "the base run failed: $(tail -3 "$BASE/run.log")"
    NFRAMES=$(ls "$BASE/ds/left" | wc -l)
}

# --------------------------------------------------------------------- input-making helpers --
# Every helper works in the current folder: the case folder.

dataset() { cp -r "$BASE/ds" "${1:-ds}"; }            # a fresh copy of the dataset
run_dir() { cp -r "$BASE/run" "${1:-run}"; }          # a fresh copy of its run folder
scenario() { write_scenario "${1:-s.yaml}"; }          # the base scenario

# set_line FILE N TEXT: line N of FILE becomes TEXT.
set_line() {
    awk -v n="$2" -v t="$3" 'NR == n { print t; next } { print }' "$1" > "$1.tmp" && mv "$1.tmp" "$1"
}

# set_key FILE KEY VALUE: the line `KEY: ...` of a flat YAML file becomes `KEY: VALUE`.
set_key() {
    awk -v k="$2" -v v="$3" 'index($0, k ":") == 1 { print k ": " v; next } { print }' "$1" \
        > "$1.tmp" && mv "$1.tmp" "$1"
}

# del_key FILE KEY: drop the line `KEY: ...`.
del_key() { awk -v k="$2" 'index($0, k ":") != 1' "$1" > "$1.tmp" && mv "$1.tmp" "$1"; }

# edit FILE SED-SCRIPT
edit() { sed -i -e "$2" "$1"; }

# repeat FORMAT N: the printf FORMAT's bytes written N times, to stdout (NUL bytes allowed).
repeat() {
    local unit
    unit=$(mktemp "$WORK/repeat.XXXXXX")
    printf "$1" > "$unit"
    local one; one=$(stat -c %s "$unit")
    while [[ $(stat -c %s "$unit") -lt $((one * $2)) ]]; do cat "$unit" "$unit" > "$unit.2"; mv "$unit.2" "$unit"; done
    head -c $((one * $2)) "$unit"
    rm -f "$unit"
}

# the first pose line (after the comment) of BASE/ds/poses.txt, as fields
pose_fields() { awk '!/^#/ && NF { print; exit }' "$BASE/ds/poses.txt"; }

# png FILE WIDTH HEIGHT BITS COLOUR_TYPE [DECLARED_W DECLARED_H]: a PNG with a noise pattern;
# with DECLARED_W/H the header claims that size while the data is of WIDTH x HEIGHT.
png() {
    "$PYTHON" - "$@" <<'EOF'
import random, struct, sys, zlib
path, w, h, bits, ctype = sys.argv[1], *map(int, sys.argv[2:6])
dw, dh = (int(sys.argv[6]), int(sys.argv[7])) if len(sys.argv) > 7 else (w, h)
channels = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
rng = random.Random(12)
row_bytes = w * channels * bits // 8
raw = b"".join(b"\0" + bytes(rng.randrange(256) for _ in range(row_bytes)) for _ in range(h))
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
with open(path, "wb") as f:
    f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", dw, dh, bits, ctype, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
EOF
}

need_python() { [[ -n "$PYTHON" ]] || SKIP="no python3 to build the PNG"; }

# pfm FILE WIDTH HEIGHT [DECLARED_W DECLARED_H]: a grey PFM, every disparity 10.0 (float LE).
pfm() {
    local w=$2 h=$3 dw=${4:-$2} dh=${5:-$3}
    { printf 'Pf\n%s %s\n-1.0\n' "$dw" "$dh"; repeat '\x00\x00\x20\x41' $((w * h)); } > "$1"
}

# middlebury DIR: a Middlebury-style folder from frame 0 of the dataset.
middlebury() {
    mkdir -p "$1"
    cp "$BASE/ds/left/000000.png" "$1/im0.png"
    cp "$BASE/ds/right/000000.png" "$1/im1.png"
    pfm "$1/disp0.pfm" 320 240
    cat > "$1/calib.txt" <<'EOF'
cam0=[160 0 159.5; 0 160 119.5; 0 0 1]
cam1=[160 0 159.5; 0 160 119.5; 0 0 1]
doffs=0
baseline=110
width=320
height=240
ndisp=64
EOF
}

# ground-plane MOT files: gt.csv and hyp.csv, two objects over three frames.
mot_files() {
    printf 'frame,id,x,y\n1,1,0,0\n2,1,0.1,0\n3,1,0.2,0\n1,2,5,5\n' > gt.csv
    printf 'frame,id,x,y\n1,10,0.1,0\n2,10,0.2,0\n3,11,0.2,0.1\n' > hyp.csv
}

# a foreign folder: what a user's home looks like, with a file that must survive.
foreign_folder() {
    mkdir -p "$1"
    echo "precious, not written by dynobs" > "$1/notes.txt"
}
must_survive() {   # post-check: FILE still holds its text
    grep -q "precious" "$1" 2>/dev/null || { NOTE="$1 is gone"; return 1; }
    NOTE="$1 kept"
}

# the common invocations
run_ds() { CMD=(run ds --out out --pictures-every 0 "$@"); }
sim_s() { CMD=(sim s.yaml --out sim --no-gt-images "$@"); }
check_cfg() { CMD=(config --check "$1"); }

# ===================================================================================== cases ==
# One function per case: it builds its inputs in the current (fresh) case folder and sets CMD,
# the dynobs arguments. It may set SKIP (a reason) or POST (a post-check command).

# --- the harness itself --------------------------------------------------------------------
c_base_run() { dataset; run_ds; }
c_base_sim() { scenario; sim_s; }

# --- dataset layout ------------------------------------------------------------------------
c_no_left() { dataset; rm -r ds/left; run_ds; }
c_no_right() { dataset; rm -r ds/right; run_ds; }
c_left_is_file() { dataset; rm -r ds/left; echo x > ds/left; run_ds; }
c_empty_image_dirs() { dataset; rm ds/left/*.png ds/right/*.png; run_ds; }
c_right_image_missing() { dataset; rm ds/right/000005.png; run_ds; }
c_extra_left_image() { dataset; cp ds/left/000009.png ds/left/000010.png; run_ds; }
c_misnamed_right() { dataset; mv ds/right/000003.png ds/right/000003x.png; run_ds; }
c_other_files_ignored() { dataset; echo notes > ds/left/README.txt; mkdir ds/right/sub; run_ds; }
c_png_zero_bytes() { dataset; : > ds/left/000004.png; run_ds; }
c_png_truncated() { dataset; head -c 600 "$BASE/ds/left/000004.png" > ds/left/000004.png; run_ds; }
c_png_is_text() { dataset; echo "this is not a picture" > ds/left/000004.png; run_ds; }
c_png_dev_zero() { dataset; rm ds/left/000004.png; ln -s /dev/zero ds/left/000004.png; run_ds; }
c_png_wrong_size() { need_python; dataset; png ds/left/000006.png 160 120 8 0; png ds/right/000006.png 160 120 8 0; run_ds; }
c_png_first_wrong_size() { need_python; dataset; png ds/left/000000.png 160 120 8 0; png ds/right/000000.png 160 120 8 0; run_ds; }
c_png_16bit() { need_python; dataset; png ds/left/000002.png 320 240 16 0; png ds/right/000002.png 320 240 16 0; run_ds; }
c_png_rgba() { need_python; dataset; png ds/left/000002.png 320 240 8 6; png ds/right/000002.png 320 240 8 6; run_ds; }
c_png_channels_differ() { need_python; dataset; png ds/left/000002.png 320 240 8 2; run_ds; }
c_png_huge_declared() { need_python; dataset; png ds/left/000003.png 320 240 8 0 100000 100000; run_ds; }

# --- times.txt -----------------------------------------------------------------------------
c_times_missing() { dataset; rm ds/times.txt; run_ds; }
c_times_empty() { dataset; : > ds/times.txt; run_ds; }
c_times_text() { dataset; set_line ds/times.txt 3 "abc"; run_ds; }
c_times_nan() { dataset; set_line ds/times.txt 3 "nan"; run_ds; }
c_times_inf() { dataset; set_line ds/times.txt 10 "inf"; run_ds; }
c_times_decreasing() { dataset; set_line ds/times.txt 4 "0.15"; run_ds; }
c_times_duplicate() { dataset; set_line ds/times.txt 4 "0.2"; run_ds; }
c_times_fewer() { dataset; sed -i '$d' ds/times.txt; run_ds; }
c_times_more() { dataset; echo 1.0 >> ds/times.txt; run_ds; }
c_times_1e300() { dataset; set_line ds/times.txt 10 "1e300"; run_ds; }
c_times_101mib() { dataset; truncate -s 101M ds/times.txt; run_ds; }

# --- poses.txt -----------------------------------------------------------------------------
pose_line() {   # pose_line FIELD VALUE: line 2 (first pose) with field FIELD (1-8) replaced
    pose_fields | awk -v f="$1" -v v="$2" '{ $f = v; print }'
}
c_poses_missing() { dataset; rm ds/poses.txt; run_ds; }
c_poses_empty() { dataset; : > ds/poses.txt; run_ds; }
c_poses_nan() { dataset; set_line ds/poses.txt 2 "$(pose_line 2 nan)"; run_ds; }
c_poses_inf() { dataset; set_line ds/poses.txt 2 "$(pose_line 3 inf)"; run_ds; }
c_poses_quat_zero() { dataset; set_line ds/poses.txt 2 "0 0 0 0.6 0 0 0 0"; run_ds; }
c_poses_quat_norm2() { dataset; set_line ds/poses.txt 2 "0 0 0 0.6 0 0 0 2"; run_ds; }
c_poses_t_1e30() { dataset; set_line ds/poses.txt 2 "$(pose_line 2 1e30)"; run_ds; }
c_poses_7_fields() { dataset; set_line ds/poses.txt 2 "$(pose_fields | cut -d' ' -f1-7)"; run_ds; }
c_poses_unsorted() { dataset; l2=$(sed -n 2p ds/poses.txt); l3=$(sed -n 3p ds/poses.txt)
    set_line ds/poses.txt 2 "$l3"; set_line ds/poses.txt 3 "$l2"; run_ds; }
c_poses_out_of_range() { dataset; awk '/^#/ { print; next } { $1 = $1 + 100; print }' \
    "$BASE/ds/poses.txt" > ds/poses.txt; run_ds; }
c_poses_none_skip() { dataset; awk '/^#/ { print; next } { $1 = $1 + 100; print }' \
    "$BASE/ds/poses.txt" > ds/poses.txt; run_ds --skip-missing-poses; }

# --- calib.yaml ----------------------------------------------------------------------------
c_calib_missing() { dataset; rm ds/calib.yaml; run_ds; }
c_calib_not_yaml() { dataset; printf 'fx: [160, \ncx: {{\n' > ds/calib.yaml; run_ds; }
c_calib_binary() { dataset; for i in {0..255}; do printf "\\x$(printf %02x "$i")"; done > ds/calib.yaml; run_ds; }
c_calib_no_fx() { dataset; del_key ds/calib.yaml fx; run_ds; }
c_calib_fx_negative() { dataset; set_key ds/calib.yaml fx -160; run_ds; }
c_calib_fx_zero() { dataset; set_key ds/calib.yaml fx 0; run_ds; }
c_calib_fx_nan() { dataset; set_key ds/calib.yaml fx .nan; run_ds; }
c_calib_fx_1e300() { dataset; set_key ds/calib.yaml fx 1e300; run_ds; }
c_calib_fx_text() { dataset; set_key ds/calib.yaml fx '"abc"'; run_ds; }
c_calib_baseline_0() { dataset; set_key ds/calib.yaml baseline_m 0; run_ds; }
c_calib_baseline_negative() { dataset; set_key ds/calib.yaml baseline_m -0.11; run_ds; }
c_calib_baseline_1e-9() { dataset; set_key ds/calib.yaml baseline_m 1e-9; run_ds; }
c_calib_baseline_1e12() { dataset; set_key ds/calib.yaml baseline_m 1e12; run_ds; }
c_calib_cx_outside() { dataset; set_key ds/calib.yaml cx 5000; run_ds; }
c_calib_width_mismatch() { dataset; set_key ds/calib.yaml width 640; set_key ds/calib.yaml height 480; run_ds; }
c_calib_distortion_1e6() { dataset; cat > ds/calib.yaml <<'EOF'
K1: [160, 0, 159.5, 0, 160, 119.5, 0, 0, 1]
D1: [1e6, 0, 0, 0]
K2: [160, 0, 159.5, 0, 160, 119.5, 0, 0, 1]
D2: [0, 0, 0, 0]
R: [1, 0, 0, 0, 1, 0, 0, 0, 1]
T: [-0.11, 0, 0]
width: 320
height: 240
EOF
    run_ds; }
c_calib_duplicate_key() { dataset; echo "fx: 170" >> ds/calib.yaml; run_ds; }
c_calib_50mb() { dataset; { cat "$BASE/ds/calib.yaml"; printf '# '; repeat x 52428800; echo; } > ds/calib.yaml; run_ds; }
c_calib_deep_nesting() { dataset; { printf 'fx: '; repeat '[' 100000; repeat ']' 100000; echo; } > ds/calib.yaml; run_ds; }
billion_laughs() {   # a flow sequence of 9 levels, each 10 aliases of the one before: 10^9 leaves
    local prev=a l
    printf '[&a [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]'
    for l in b c d e f g h i; do
        printf ', &%s [*%s, *%s, *%s, *%s, *%s, *%s, *%s, *%s, *%s, *%s]' "$l" $prev $prev $prev $prev $prev $prev $prev $prev $prev $prev
        prev=$l
    done
    printf ']\n'
}
c_calib_billion_laughs() { dataset; { grep -v '^fx:' "$BASE/ds/calib.yaml"; printf 'fx: '; billion_laughs; } > ds/calib.yaml; run_ds; }
c_cfg_billion_laughs() { { printf 'stereo: {num_disparities: '; billion_laughs | tr -d '\n'; printf '}\n'; } > c.yaml; check_cfg c.yaml; }
c_calib_is_dir() { dataset; rm ds/calib.yaml; mkdir ds/calib.yaml; run_ds; }

# --- pipeline config YAML (--config / config --check) --------------------------------------
cfg() { printf '%s\n' "$@" > c.yaml; }
c_cfg_unknown_key() { cfg 'stereo:' '  num_disparity: 64'; check_cfg c.yaml; }
c_cfg_wrong_type() { cfg 'filter:' '  max_depth_m: "far"'; check_cfg c.yaml; }
c_cfg_ndisp_1600000() { cfg 'stereo: {num_disparities: 1600000}'; check_cfg c.yaml; }
c_cfg_block_even() { cfg 'stereo: {block_size: 4}'; check_cfg c.yaml; }
c_cfg_downsample_0() { cfg 'stereo: {downsample_factor: 0}'; check_cfg c.yaml; }
c_cfg_resolution_1e-9() { cfg 'cost_grid: {resolution_m: 1e-9}'; check_cfg c.yaml; }
c_cfg_grid_cells_1e9() { cfg 'cost_grid: {width_cells: 1000000000, height_cells: 1000000000}'; check_cfg c.yaml; }
c_cfg_voxel_negative() { cfg 'filter: {voxel_size_m: -0.05}'; check_cfg c.yaml; }
c_cfg_eps_nan() { cfg 'clustering: {eps_m: .nan}'; check_cfg c.yaml; }
c_cfg_kalman_inf() { cfg 'motion: {kalman: {process_noise: .inf}}'; check_cfg c.yaml; }
c_cfg_nms_2() { cfg 'people_detector: {nms_iou: 2}'; check_cfg c.yaml; }
c_cfg_threads_1e6() { dataset; cfg 'num_threads: 1000000'; run_ds --config c.yaml; }
c_cfg_duplicate_key() { cfg 'filter:' '  max_depth_m: 5' '  max_depth_m: 6'; check_cfg c.yaml; }
c_cfg_empty() { : > c.yaml; check_cfg c.yaml; }
c_cfg_list() { cfg '- stereo' '- filter'; check_cfg c.yaml; }
c_cfg_section_scalar() { cfg 'stereo: 5'; check_cfg c.yaml; }
c_cfg_run_grid_huge() { dataset; cfg 'cost_grid: {width_cells: 100000, height_cells: 100000}'; run_ds --config c.yaml; }
c_cfg_run_missing() { dataset; run_ds --config nope.yaml; }

# --- scenario YAML (sim) -------------------------------------------------------------------
c_scen_duration_1e6() { scenario; edit s.yaml 's/^duration_s: .*/duration_s: 1e6/'; sim_s; }
c_scen_duration_1e300() { scenario; edit s.yaml 's/^duration_s: .*/duration_s: 1e300/'; sim_s; }
c_scen_duration_nan() { scenario; edit s.yaml 's/^duration_s: .*/duration_s: .nan/'; sim_s; }
c_scen_duration_negative() { scenario; edit s.yaml 's/^duration_s: .*/duration_s: -1/'; sim_s; }
c_scen_rate_1e9() { scenario; edit s.yaml 's/frame_rate_hz: 10/frame_rate_hz: 1e9/'; sim_s; }
c_scen_width_2e9() { scenario; edit s.yaml 's/width: 320/width: 2000000000/'; sim_s; }
c_scen_speed_negative() { scenario; edit s.yaml 's/speed_mps: 1.0/speed_mps: -1.0/'; sim_s; }
c_scen_unknown_type() { scenario; edit s.yaml 's/type: person/type: dragon/'; sim_s; }
c_scen_height_nan() { scenario; echo '    height_m: .nan' >> s.yaml; sim_s; }
c_scen_group_1e9() { scenario; echo '    group: {count: 1000000000}' >> s.yaml; sim_s; }
c_scen_blur_1e6() { scenario; edit s.yaml 's/render: {num_threads: 1}/render: {num_threads: 1, motion_blur_samples: 1000001}/'; sim_s; }
c_scen_no_waypoints() { scenario; edit s.yaml 's/waypoints: \[\[3, -2\], \[3, 2\]\], //'; sim_s; }
c_scen_octaves_100() { scenario; echo 'floor_texture: {octaves: 100}' >> s.yaml; sim_s; }
c_scen_2mib() { scenario; { printf '# '; repeat x 2097152; echo; } >> s.yaml; sim_s; }
c_scen_threads_flag_1e6() { scenario; sim_s --threads 1000000; }

# --- eval inputs ---------------------------------------------------------------------------
c_eval_base() { dataset; run_dir; CMD=(eval ds run); }
c_eval_gt_empty() { dataset; run_dir; head -1 "$BASE/ds/gt/objects.csv" > ds/gt/objects.csv; CMD=(eval ds run); }
c_eval_no_gt() { dataset; run_dir; rm -r ds/gt; CMD=(eval ds run); }
c_eval_tracks_20mb_line() { dataset; run_dir; { head -1 "$BASE/run/tracks.csv"; repeat 1234567890 2097152; echo; } > run/tracks.csv; CMD=(eval ds run); }
c_eval_tracks_garbage() { dataset; run_dir; head -c 3000 "$BASE/ds/left/000000.png" > run/tracks.csv; CMD=(eval ds run); }
c_eval_tracks_missing() { dataset; run_dir; rm run/tracks.csv; CMD=(eval ds run); }
c_eval_ply_truncated() { dataset; run_dir; f=$(ls run/clouds/*.ply | head -1); head -c 500 "$BASE/run/clouds/${f##*/}" > "$f"; CMD=(eval ds run); }
c_evalmot_wrong_columns() { mot_files; printf 'frame,id,x\n1,1,0\n' > gt.csv; CMD=(eval-mot --gt gt.csv --hyp hyp.csv); }
c_evalmot_gt_empty() { mot_files; echo frame,id,x,y > gt.csv; CMD=(eval-mot --gt gt.csv --hyp hyp.csv); }
c_evalmot_nan() { mot_files; printf 'frame,id,x,y\n1,10,nan,0\n' > hyp.csv; CMD=(eval-mot --gt gt.csv --hyp hyp.csv); }
c_evalmot_frame_huge() { mot_files; printf 'frame,id,x,y\n99999999999,10,0,0\n' > hyp.csv; CMD=(eval-mot --gt gt.csv --hyp hyp.csv); }
c_evalmot_box_negative() { printf '1,1,10,10,-5,20,1,-1,-1,-1\n' > gt.csv; printf '1,1,10,10,5,20,1,-1,-1,-1\n' > hyp.csv
    CMD=(eval-mot --gt gt.csv --hyp hyp.csv --boxes); }
c_evalmot_dense_frame() {   # 2000 objects and 2000 tracks in one frame: the assignment's size
    { echo frame,id,x,y; for ((i = 0; i < 2000; i++)); do echo "1,$i,$((i % 50)),$((i / 50))"; done; } > gt.csv
    { echo frame,id,x,y; for ((i = 0; i < 2000; i++)); do echo "1,$i,$((i % 50)),$((i / 50)).1"; done; } > hyp.csv
    CMD=(eval-mot --gt gt.csv --hyp hyp.csv); }
c_evaldisp_base() { middlebury mb; CMD=(eval-disparity mb); }
c_evaldisp_pfm_truncated() { middlebury mb; head -c 1000 mb/disp0.pfm > mb/t && mv mb/t mb/disp0.pfm; CMD=(eval-disparity mb); }
c_evaldisp_pfm_huge() { middlebury mb; pfm mb/disp0.pfm 4 4 1000000 1000000; CMD=(eval-disparity mb); }
c_evaldisp_pfm_text() { middlebury mb; echo "not a pfm" > mb/disp0.pfm; CMD=(eval-disparity mb); }
c_evaldisp_no_im1() { middlebury mb; rm mb/im1.png; CMD=(eval-disparity mb); }
c_evaldisp_size_mismatch() { middlebury mb; pfm mb/disp0.pfm 160 120; CMD=(eval-disparity mb); }

# --- people detector -----------------------------------------------------------------------
images() { mkdir -p img; cp "$BASE"/ds/left/00000[0-2].png img/; }
detect() { CMD=(detect img --out dets.csv "$@"); }
c_det_model_missing() { images; detect --backend darknet --model nope.cfg --weights nope.weights; }
c_det_darknet_corrupt() { images; echo "[net]" > bad.cfg; echo "width=what" >> bad.cfg; head -c 4096 "$BASE/ds/left/000000.png" > bad.weights
    detect --backend darknet --model bad.cfg --weights bad.weights; }
c_det_onnx_corrupt() { images; head -c 4096 "$BASE/ds/left/000001.png" > bad.onnx; detect --backend onnx --model bad.onnx; }
c_det_caffe_corrupt() { images; echo "layer { name: " > bad.prototxt; : > bad.caffemodel; detect --backend caffe --model bad.prototxt --weights bad.caffemodel; }
c_det_unknown_backend() { images; detect --backend yolo9000; }
c_det_file_garbage() { images; printf 'image,x,y,w,h,score\n000000.png,1,2,nan,4,0.9\n' > boxes.csv; detect --backend file --model boxes.csv; }
c_det_image_text() { images; echo text > img/000001.png; detect --backend hog; }
c_det_run_file_backend() { dataset; printf 'image,x,y,w,h,score\n000000.png,1,2,3,4,abc\n' > ds/detections.csv
    cfg 'detect_people: true' 'people_detector: {backend: file, model: ds/detections.csv}'; run_ds --config c.yaml; }

# --- CLI usage -----------------------------------------------------------------------------
c_cli_unknown_option() { dataset; run_ds --bogus; }
c_cli_missing_value() { dataset; CMD=(run ds --out); }
c_cli_max_frames_0() { dataset; run_ds --max-frames 0; }
c_cli_max_frames_negative() { dataset; run_ds --max-frames -1; }
c_cli_max_frames_text() { dataset; run_ds --max-frames abc; }
c_cli_max_frames_1e99() { dataset; run_ds --max-frames 1e99; }
c_cli_max_frames_overflow() { dataset; run_ds --max-frames 99999999999999999999999; }
c_cli_loop_0() { dataset; run_ds --loop 0; }
c_cli_loop_huge() { dataset; run_ds --loop 1000000000 --max-frames 20; }
c_cli_grid_every_negative() { dataset; run_ds --grid-every -5; }
c_cli_extra_positional() { dataset; run_ds extra_arg; }
c_cli_file_for_folder() { dataset; CMD=(run ds/times.txt --out out); }
c_cli_no_dataset() { CMD=(run --out out); }
c_cli_empty_dataset_arg() { CMD=(run "" --out out); }
c_cli_unknown_command() { CMD=(frobnicate); }
c_cli_threshold_nan() { mot_files; CMD=(eval-mot --gt gt.csv --hyp hyp.csv --threshold nan); }
c_cli_min_visible_2() { dataset; run_dir; CMD=(eval ds run --min-visible 2); }
c_cli_preview_frame() { scenario; CMD=(sim s.yaml --preview p.png --preview-frame 1000); }
c_cli_sim_threads_0() { scenario; sim_s --threads 0; }
c_cli_bench_no_out() { mkdir suite; CMD=(bench suite); }

# --- output folders ------------------------------------------------------------------------
c_out_is_file() { dataset; echo x > out; run_ds; }
c_out_under_file() { dataset; echo x > f; CMD=(run ds --out f/sub --pictures-every 0); }
c_out_foreign() { dataset; foreign_folder home; CMD=(run ds --out home --pictures-every 0); POST="must_survive home/notes.txt"; }
c_out_cwd() { dataset; echo "precious" > notes.txt; CMD=(run ds --out . --pictures-every 0); POST="must_survive notes.txt"; }
c_out_symlink_foreign() { dataset; foreign_folder home; ln -s home link; CMD=(run ds --out link --pictures-every 0); POST="must_survive home/notes.txt"; }
c_out_force() { dataset; foreign_folder home; CMD=(run ds --out home --force --pictures-every 0); POST="must_survive_moved home"; }
must_survive_moved() { local old; old=$(ls -d "$1".old-* 2>/dev/null | head -1)
    [[ -n "$old" ]] && must_survive "$old/notes.txt" || { NOTE="no $1.old-*/notes.txt"; return 1; }
    NOTE="$1.old-*/notes.txt kept"; }
c_out_unwritable() { dataset; mkdir out; chmod 500 out
    [[ $(id -u) -eq 0 ]] && SKIP="running as root: permissions do not apply"; run_ds; }
c_out_locked() { dataset; (exec "$DYNOBS" run ds --out out --loop 100 --pictures-every 0 --grid-every 0 >bg.log 2>&1) &
    BG_PID=$!; wait_for out/tracks.csv; run_ds; }
# A folder dynobs marked: sim replaces only a dataset's own entries, the user's file stays
# (valid; checked after).
c_out_marked_user_file_sim() { "$DYNOBS" run "$BASE/ds" --out out --pictures-every 0 --max-frames 2 >/dev/null 2>&1
    echo "precious, my notes" > out/notes.txt; scenario; CMD=(sim s.yaml --out out --no-gt-images)
    POST="must_survive out/notes.txt"; }
c_out_dataset_as_sim_out() { scenario; dataset; echo "precious" > ds/notes.txt; CMD=(sim s.yaml --out ds --no-gt-images); POST="must_survive ds/notes.txt"; }
c_bench_bad_scenario() { mkdir suite; scenario suite/a.yaml; scenario suite/b.yaml; edit suite/b.yaml 's/^duration_s: .*/duration_s: zero/'
    CMD=(bench suite --out rep --max-frames 3); }
c_bench_empty_suite() { mkdir suite; CMD=(bench suite --out rep); }
c_bench_out_foreign() { mkdir suite; scenario suite/a.yaml; foreign_folder rep; CMD=(bench suite --out rep --max-frames 3); POST="must_survive rep/notes.txt"; }

wait_for() { local i; for ((i = 0; i < 100; i++)); do [[ -e "$1" ]] && return; sleep 0.1; done; }

# ================================================================================ case table ==
# class | case | expected text in the message (=valid: exit 0 expected) | function
CASES=$(cat <<'EOF'
harness          | the unmodified dataset                          | =valid              | c_base_run
harness          | the unmodified scenario                         | =valid              | c_base_sim
dataset layout   | left/ missing                                   | left                | c_no_left
dataset layout   | right/ missing                                  | right               | c_no_right
dataset layout   | left is a file, not a folder                    | left                | c_left_is_file
dataset layout   | no images in left/ and right/                   | left                | c_empty_image_dirs
dataset layout   | one right image missing                         | 000005.png          | c_right_image_missing
dataset layout   | one extra left image                            | 000010.png          | c_extra_left_image
dataset layout   | a right image mis-named                         | 000003              | c_misnamed_right
dataset layout   | a README.txt and a sub-folder among the images  | =valid              | c_other_files_ignored
dataset layout   | zero-byte PNG                                   | 000004.png          | c_png_zero_bytes
dataset layout   | truncated PNG (600 bytes)                       | 000004.png          | c_png_truncated
dataset layout   | a text file named .png                          | 000004.png          | c_png_is_text
dataset layout   | a PNG that is a link to /dev/zero               | 000004.png          | c_png_dev_zero
dataset layout   | frame 6 is 160x120 (calibration 320x240)        | 000006.png          | c_png_wrong_size
dataset layout   | frame 0 is 160x120 (calibration 320x240)        | 000000.png          | c_png_first_wrong_size
dataset layout   | a 16-bit grey frame (documented: scaled)        | =valid              | c_png_16bit
dataset layout   | a 4-channel RGBA frame (documented: alpha dropped) | =valid           | c_png_rgba
dataset layout   | left grey+alpha, right grey                     | 000002.png          | c_png_channels_differ
dataset layout   | PNG header declaring 100000x100000              | 000003.png          | c_png_huge_declared
times.txt        | missing                                         | times.txt           | c_times_missing
times.txt        | empty                                           | times.txt           | c_times_empty
times.txt        | a line 'abc'                                    | times.txt           | c_times_text
times.txt        | a line 'nan'                                    | times.txt           | c_times_nan
times.txt        | last line 'inf'                                 | times.txt           | c_times_inf
times.txt        | times decrease                                  | times.txt           | c_times_decreasing
times.txt        | a duplicate time                                | times.txt           | c_times_duplicate
times.txt        | one line fewer than images                      | times.txt           | c_times_fewer
times.txt        | one line more than images                       | times.txt           | c_times_more
times.txt        | last time 1e300                                 | 000009.png          | c_times_1e300
times.txt        | a 101 MiB file                                  | times.txt           | c_times_101mib
poses.txt        | missing                                         | poses.txt           | c_poses_missing
poses.txt        | empty                                           | poses.txt           | c_poses_empty
poses.txt        | tx nan                                          | poses.txt           | c_poses_nan
poses.txt        | ty inf                                          | poses.txt           | c_poses_inf
poses.txt        | zero quaternion                                 | poses.txt           | c_poses_quat_zero
poses.txt        | quaternion of norm 2                            | poses.txt           | c_poses_quat_norm2
poses.txt        | translation 1e30                                | poses.txt           | c_poses_t_1e30
poses.txt        | a line of 7 fields                              | poses.txt           | c_poses_7_fields
poses.txt        | two lines swapped (unsorted)                    | poses.txt           | c_poses_unsorted
poses.txt        | pose times 100 s after the frames               | 000000.png          | c_poses_out_of_range
poses.txt        | no frame has a pose, --skip-missing-poses       | pose                | c_poses_none_skip
calib.yaml       | missing                                         | calib.yaml          | c_calib_missing
calib.yaml       | not YAML                                        | calib.yaml          | c_calib_not_yaml
calib.yaml       | 256 bytes of binary                             | calib.yaml          | c_calib_binary
calib.yaml       | fx missing                                      | fx                  | c_calib_no_fx
calib.yaml       | fx -160                                         | fx                  | c_calib_fx_negative
calib.yaml       | fx 0                                            | fx                  | c_calib_fx_zero
calib.yaml       | fx .nan                                         | fx                  | c_calib_fx_nan
calib.yaml       | fx 1e300                                        | fx                  | c_calib_fx_1e300
calib.yaml       | fx "abc"                                        | fx                  | c_calib_fx_text
calib.yaml       | baseline_m 0                                    | baseline_m          | c_calib_baseline_0
calib.yaml       | baseline_m -0.11                                | baseline_m          | c_calib_baseline_negative
calib.yaml       | baseline_m 1e-9                                 | baseline_m          | c_calib_baseline_1e-9
calib.yaml       | baseline_m 1e12                                 | baseline_m          | c_calib_baseline_1e12
calib.yaml       | cx 5000 (outside the image)                     | cx                  | c_calib_cx_outside
calib.yaml       | width/height 640x480 (images 320x240)           | width               | c_calib_width_mismatch
calib.yaml       | rig form, D1 k1 = 1e6                           | D1                  | c_calib_distortion_1e6
calib.yaml       | fx twice                                        | fx                  | c_calib_duplicate_key
calib.yaml       | a 50 MiB file                                   | calib.yaml          | c_calib_50mb
calib.yaml       | 100000 nested [                                 | calib.yaml          | c_calib_deep_nesting
calib.yaml       | fx: billion laughs (10^9 leaves via aliases)    | fx                  | c_calib_billion_laughs
calib.yaml       | a folder named calib.yaml                       | calib.yaml          | c_calib_is_dir
config YAML      | unknown key stereo.num_disparity                | num_disparity       | c_cfg_unknown_key
config YAML      | filter.max_depth_m "far"                        | max_depth_m         | c_cfg_wrong_type
config YAML      | stereo.num_disparities 1600000                  | num_disparities     | c_cfg_ndisp_1600000
config YAML      | stereo.block_size 4 (even)                      | block_size          | c_cfg_block_even
config YAML      | stereo.downsample_factor 0                      | downsample_factor   | c_cfg_downsample_0
config YAML      | cost_grid.resolution_m 1e-9                     | resolution_m        | c_cfg_resolution_1e-9
config YAML      | cost_grid 1e9 x 1e9 cells                       | width_cells         | c_cfg_grid_cells_1e9
config YAML      | filter.voxel_size_m -0.05                       | voxel_size_m        | c_cfg_voxel_negative
config YAML      | clustering.eps_m .nan                           | eps_m               | c_cfg_eps_nan
config YAML      | motion.kalman.process_noise .inf                | process_noise       | c_cfg_kalman_inf
config YAML      | people_detector.nms_iou 2                       | nms_iou             | c_cfg_nms_2
config YAML      | run with num_threads 1000000                    | num_threads         | c_cfg_threads_1e6
config YAML      | num_disparities: billion laughs (10^9 leaves)   | num_disparities     | c_cfg_billion_laughs
config YAML      | filter.max_depth_m twice                        | max_depth_m         | c_cfg_duplicate_key
config YAML      | empty file (no overrides)                       | =valid              | c_cfg_empty
config YAML      | a list instead of a map                         | c.yaml              | c_cfg_list
config YAML      | stereo: 5 (a scalar section)                    | stereo              | c_cfg_section_scalar
config YAML      | run with a 100000 x 100000-cell grid            | width_cells         | c_cfg_run_grid_huge
config YAML      | run --config of a missing file                  | nope.yaml           | c_cfg_run_missing
scenario YAML    | duration_s 1e6                                  | duration_s          | c_scen_duration_1e6
scenario YAML    | duration_s 1e300                                | duration_s          | c_scen_duration_1e300
scenario YAML    | duration_s .nan                                 | duration_s          | c_scen_duration_nan
scenario YAML    | duration_s -1                                   | duration_s          | c_scen_duration_negative
scenario YAML    | rig.frame_rate_hz 1e9                           | frame_rate_hz       | c_scen_rate_1e9
scenario YAML    | rig.width 2e9                                   | width               | c_scen_width_2e9
scenario YAML    | an agent's speed_mps -1                         | speed_mps           | c_scen_speed_negative
scenario YAML    | agent type dragon                               | type                | c_scen_unknown_type
scenario YAML    | an agent's height_m .nan                        | height_m            | c_scen_height_nan
scenario YAML    | group count 1e9                                 | count               | c_scen_group_1e9
scenario YAML    | motion_blur_samples 1000001                     | motion_blur_samples | c_scen_blur_1e6
scenario YAML    | an agent without waypoints                      | waypoints           | c_scen_no_waypoints
scenario YAML    | floor_texture.octaves 100                       | octaves             | c_scen_octaves_100
scenario YAML    | a 2 MiB scenario file                           | s.yaml              | c_scen_2mib
scenario YAML    | sim --threads 1000000                           | --threads           | c_scen_threads_flag_1e6
eval inputs      | eval of the unmodified run                      | =valid              | c_eval_base
eval inputs      | gt/objects.csv header only (a scene without agents) | =valid          | c_eval_gt_empty
eval inputs      | gt/ missing                                     | gt                  | c_eval_no_gt
eval inputs      | tracks.csv with a 20 MiB line                   | tracks.csv          | c_eval_tracks_20mb_line
eval inputs      | tracks.csv of PNG bytes                         | tracks.csv          | c_eval_tracks_garbage
eval inputs      | tracks.csv missing                              | tracks.csv          | c_eval_tracks_missing
eval inputs      | a cloud PLY truncated to 500 bytes              | .ply                | c_eval_ply_truncated
eval inputs      | eval-mot: gt.csv header only                    | gt.csv              | c_evalmot_gt_empty
eval inputs      | eval-mot: gt with 3 columns                     | gt.csv              | c_evalmot_wrong_columns
eval inputs      | eval-mot: hyp x nan                             | hyp.csv             | c_evalmot_nan
eval inputs      | eval-mot: frame 99999999999                     | hyp.csv             | c_evalmot_frame_huge
eval inputs      | eval-mot --boxes: negative width                | gt.csv              | c_evalmot_box_negative
eval inputs      | eval-mot: 2000 objects and tracks in one frame  | =valid              | c_evalmot_dense_frame
eval inputs      | eval-disparity of a valid folder                | =valid              | c_evaldisp_base
eval inputs      | eval-disparity: PFM truncated                   | disp0.pfm           | c_evaldisp_pfm_truncated
eval inputs      | eval-disparity: PFM declaring 1e6 x 1e6         | disp0.pfm           | c_evaldisp_pfm_huge
eval inputs      | eval-disparity: PFM of text                     | disp0.pfm           | c_evaldisp_pfm_text
eval inputs      | eval-disparity: im1.png missing                 | im1.png             | c_evaldisp_no_im1
eval inputs      | eval-disparity: PFM 160x120, images 320x240     | disp0.pfm           | c_evaldisp_size_mismatch
detector         | darknet model file missing                      | nope.cfg            | c_det_model_missing
detector         | darknet .cfg/.weights garbage                   | bad.                | c_det_darknet_corrupt
detector         | onnx model of PNG bytes                         | bad.onnx            | c_det_onnx_corrupt
detector         | caffe prototxt cut, empty caffemodel            | bad.                | c_det_caffe_corrupt
detector         | --backend yolo9000                              | backend             | c_det_unknown_backend
detector         | file backend: box width nan                     | boxes.csv           | c_det_file_garbage
detector         | detect: an image of text                        | 000001.png          | c_det_image_text
detector         | run, file backend: score abc                    | detections.csv      | c_det_run_file_backend
CLI usage        | unknown option --bogus                          | --bogus             | c_cli_unknown_option
CLI usage        | --out without its value                         | --out               | c_cli_missing_value
CLI usage        | --max-frames 0                                  | --max-frames        | c_cli_max_frames_0
CLI usage        | --max-frames -1                                 | --max-frames        | c_cli_max_frames_negative
CLI usage        | --max-frames abc                                | --max-frames        | c_cli_max_frames_text
CLI usage        | --max-frames 1e99                               | --max-frames        | c_cli_max_frames_1e99
CLI usage        | --max-frames 99999999999999999999999            | --max-frames        | c_cli_max_frames_overflow
CLI usage        | --loop 0                                        | --loop              | c_cli_loop_0
CLI usage        | --loop 1000000000 --max-frames 20               | =valid              | c_cli_loop_huge
CLI usage        | --grid-every -5                                 | --grid-every        | c_cli_grid_every_negative
CLI usage        | an extra positional argument                    | extra_arg           | c_cli_extra_positional
CLI usage        | a file given as DATASET                         | times.txt           | c_cli_file_for_folder
CLI usage        | run without DATASET                             | dataset             | c_cli_no_dataset
CLI usage        | DATASET ""                                      | dataset             | c_cli_empty_dataset_arg
CLI usage        | unknown command                                 | frobnicate          | c_cli_unknown_command
CLI usage        | eval-mot --threshold nan                        | --threshold         | c_cli_threshold_nan
CLI usage        | eval --min-visible 2                            | --min-visible       | c_cli_min_visible_2
CLI usage        | sim --preview-frame 1000 (10 frames)            | --preview-frame     | c_cli_preview_frame
CLI usage        | sim --threads 0                                 | --threads           | c_cli_sim_threads_0
CLI usage        | bench without --out                             | --out               | c_cli_bench_no_out
output folders   | --out an existing file                          | out                 | c_out_is_file
output folders   | --out below a file                              | f/sub               | c_out_under_file
output folders   | --out a foreign folder (a fake home)            | home                | c_out_foreign
output folders   | --out . holding the dataset and a user file     | .:                  | c_out_cwd
output folders   | --out a link to a foreign folder                | link                | c_out_symlink_foreign
output folders   | --out a foreign folder --force (moved aside)    | =valid              | c_out_force
output folders   | --out an unwritable folder (chmod 500)          | out                 | c_out_unwritable
output folders   | --out a folder another run holds                | out                 | c_out_locked
output folders   | sim --out a dynobs run folder with a user file  | =valid              | c_out_marked_user_file_sim
output folders   | sim --out a dynobs dataset with a user file     | =valid              | c_out_dataset_as_sim_out
output folders   | bench: one scenario of the suite broken         | b.yaml              | c_bench_bad_scenario
output folders   | bench: a suite folder without scenarios         | suite               | c_bench_empty_suite
output folders   | bench --out a foreign folder                    | rep                 | c_bench_out_foreign
EOF
)

# ==================================================================================== runner ==

# execute: runs CMD in the current folder with the timeout and memory cap (its output in
# output.log); sets RC, OUTPUT (the first MB, as valid UTF-8) and SECONDS_TAKEN.
execute() {
    local start=$EPOCHREALTIME
    { (ulimit -v "$MEM_KIB"; exec timeout -k 5 "$TIMEOUT_S" "$DYNOBS" "${CMD[@]}") > output.log 2>&1 < /dev/null; } 2>/dev/null
    RC=$?
    OUTPUT=$(head -c 1000000 output.log | tr -d '\000' | iconv -f UTF-8 -t UTF-8 -c)
    SECONDS_TAKEN=$(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }')
}

# message: the line of OUTPUT that reports the outcome: the first `dynobs CMD: ...` line, else
# the first line of a crash or OpenCV error, else the last line.
message() {
    local text
    text=$(printf '%s\n' "$OUTPUT" | tr '\r' '\n' | tr -d '\001-\010\013-\037\177' | grep -av '^[[:space:]]*$')
    printf '%s\n' "$text" | grep -am1 -E '^dynobs[a-z -]*: ' && return
    printf '%s\n' "$text" | grep -am1 -iE 'terminate|error|assert|what\(\)|fault|abort' && return
    [[ -n "$text" ]] && printf '%s\n' "$text" | tail -n 1 || echo "(no output)"
}

# classify EXPECT: the outcome of RC and MSG.
classify() {
    local expect=$1
    if [[ $RC -eq 124 || $RC -eq 137 ]]; then echo "HANG (killed after ${TIMEOUT_S} s)"; return; fi
    if grep -qiE 'bad_alloc|out of memory|failed to allocate|insufficient memory|cannot allocate' <<< "$MSG"; then
        echo "OOM"; return
    fi
    if [[ $RC -ge 128 ]]; then echo "CRASH (signal $((RC - 128)))"; return; fi
    if [[ "$expect" == "=valid" ]]; then
        if [[ $RC -eq 0 ]]; then echo "accepted (valid)"; else echo "refused (valid)"; fi
        return
    fi
    if [[ $RC -eq 0 ]]; then echo "exit 0"; return; fi
    if [[ $RC -ne 1 && $RC -ne 2 ]]; then echo "exit $RC"; return; fi
    if grep -qiF -- "$expect" <<< "$MSG"; then echo "clear error"; else echo "unclear message"; fi
}

trim() { local s=$1; s=${s#"${s%%[![:space:]]*}"}; printf '%s' "${s%"${s##*[![:space:]]}"}"; }
md_cell() { local s=${1//|/\\|}; printf '%s' "${s//$'\t'/ }"; }     # one Markdown cell
shorten() { local s=$1; if [[ ${#s} -gt 90 ]]; then s="${s:0:89}…"; fi; printf '%s' "$s"; }

# run_case CLASS NAME EXPECT FUNCTION: prints one table row.
run_case() {
    local class=$1 name=$2 expect=$3 func=$4 dir outcome
    N=$((N + 1))
    dir=$WORK/cases/$(printf '%03d' "$N")-$func
    mkdir -p "$dir" && cd "$dir" || die "cannot enter $dir"
    CMD=() SKIP="" POST="" NOTE="" BG_PID=""
    "$func" > setup.log 2>&1
    if [[ -n "$SKIP" ]]; then
        RC="-" MSG="" outcome="skipped ($SKIP)"
    else
        execute
        MSG=$(message | sed -E -e 's/^dynobs [a-z-]+: //' -e "s|$dir/||g")
        outcome=$(classify "$expect")
        if [[ $outcome != HANG* ]] && awk -v t="$SECONDS_TAKEN" -v m="$SLOW_S" 'BEGIN { exit !(t > m) }'; then
            outcome="SLOW ($outcome after $SECONDS_TAKEN s)"
        fi
        if [[ -n "$POST" ]]; then
            if $POST; then outcome="$outcome; $NOTE"; else outcome="DATA LOSS ($NOTE)"; fi
        fi
    fi
    if [[ -n "$BG_PID" ]]; then kill "$BG_PID" 2>/dev/null; wait "$BG_PID" 2>/dev/null; BG_PID=""; fi
    cd "$WORK" || die "cannot return to $WORK"
    local kind=${outcome%%;*}; [[ $kind == "accepted (valid)" ]] || kind=${kind%% (*}
    COUNTS[$kind]=$(( ${COUNTS[$kind]:-0} + 1 ))
    case $outcome in
        "clear error"* | "accepted (valid)"* | skipped*) ;;
        *) FAILED=$((FAILED + 1)) ;;
    esac
    printf '| %s | %s | `%s` | %s | %s | %s |\n' "$(md_cell "$class")" "$(md_cell "$name")" \
        "$(md_cell "$(shorten "dynobs ${CMD[*]}")")" "$RC" "$(md_cell "$(shorten "$MSG")")" \
        "$(md_cell "$outcome")"
}

main() {
    setup_work_dir
    trap cleanup EXIT
    render_base
    echo "dynobs: $DYNOBS; work folder: $WORK; base dataset: $NFRAMES frames of 320x240;" \
         "timeout ${TIMEOUT_S} s, ulimit -v ${MEM_KIB} KiB per case"
    echo
    echo "| class | case | command | exit | message | outcome |"
    echo "|---|---|---|---|---|---|"
    declare -gA COUNTS=()
    N=0 FAILED=0
    local class name expect func
    while IFS='|' read -r class name expect func; do
        class=$(trim "$class") name=$(trim "$name") expect=$(trim "$expect") func=$(trim "$func")
        [[ -z "$func" ]] && continue
        [[ -n "$ONLY" && ! "$func" =~ $ONLY ]] && continue
        run_case "$class" "$name" "$expect" "$func"
    done <<< "$CASES"
    echo
    local summary="" k
    while read -r k; do summary+="${summary:+, }${COUNTS[$k]} $k"; done < <(printf '%s\n' "${!COUNTS[@]}" | sort)
    echo "$N cases: $summary; $FAILED not a clear error or an accepted valid input"
    [[ $KEEP -eq 1 ]] && echo "inputs and outputs kept in $WORK"
    [[ $FAILED -eq 0 ]]
}

main
