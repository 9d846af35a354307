# The people detector on: Yolo-Fastest 1.1 body model (Darknet, 320 x 320, person only) from
# ../shared/data/yolo-fastest/ (docs/people-detector.md). Run from the repository root so that
# the paths resolve. Everything else stays at the defaults (config/README.md). Used for the
# "with the detector" timing of docs/PERFORMANCE.md:
#   build/dynobs bench scenarios --out out/timing --timing --detector config --config config/yolo-fastest.yaml

detect_people: true
people_detector:
  backend: darknet
  model: ../shared/data/yolo-fastest/yolo-fastest-1.1_body.cfg
  weights: ../shared/data/yolo-fastest/yolo-fastest-1.1_body.weights
