"""docs/schema/*.json against what rastertruth reads and writes, with a JSON Schema validator (Debian's
python3-jsonschema): every shipped scene and suite validates, a fresh report.json validates (its resolved
"parameters" against the scene schema), broken documents do not, and docs/schema/scene.json is what
`rastertruth schema scene` prints (the schema tables and the file in step).

Usage: validate_schemas.py RASTERTRUTH_BINARY SOURCE_DIR. Exit 77 (CTest's skip) without jsonschema."""
import glob
import json
import os
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    print("skipped: python3-jsonschema is not installed (scripts/setup.sh installs it)")
    sys.exit(77)

binary, source = sys.argv[1], sys.argv[2]
schema_dir = os.path.join(source, "docs", "schema")
schemas = {name: json.load(open(os.path.join(schema_dir, name + ".json"))) for name in ("scene", "suite", "report")}
store = {s["$id"]: s for s in schemas.values()}
failures = []


def validator(name):
    schema = schemas[name]
    resolver = jsonschema.RefResolver(base_uri=schema["$id"], referrer=schema, store=store)
    return jsonschema.Draft202012Validator(schema, resolver=resolver)


def expect(name, doc, valid, what):
    errors = list(validator(name).iter_errors(doc))
    if valid and errors:
        failures.append(f"{what}: rejected by the {name} schema: {errors[0].message} at {list(errors[0].path)}")
    if not valid and not errors:
        failures.append(f"{what}: accepted by the {name} schema, which should reject it")


for name in schemas:
    jsonschema.Draft202012Validator.check_schema(schemas[name])

printed = json.loads(subprocess.run([binary, "schema", "scene"], check=True, capture_output=True, text=True).stdout)
if printed != schemas["scene"]:
    failures.append("docs/schema/scene.json differs from `rastertruth schema scene`: regenerate it with "
                    "rastertruth schema scene > docs/schema/scene.json")
for which in ("suite", "report"):
    out = json.loads(subprocess.run([binary, "schema", which], check=True, capture_output=True, text=True).stdout)
    if out != schemas[which]:
        failures.append(f"`rastertruth schema {which}` is not docs/schema/{which}.json")

scenes = sorted(glob.glob(os.path.join(source, "scenes", "*.json")))
suites = sorted(glob.glob(os.path.join(source, "scenes", "ci", "*.json")))
assert scenes and suites, "no shipped scenes or suites found"
for path in scenes:
    expect("scene", json.load(open(path)), True, os.path.relpath(path, source))
for path in suites:
    expect("suite", json.load(open(path)), True, os.path.relpath(path, source))

# Documents rastertruth rejects that the schemas reject too.
expect("scene", {"camera": {"width": 0}}, False, "camera.width 0")
expect("scene", {"objects": [{"type": "sphere", "radius": 1, "colour": [1, 0, 0]}]}, False, "an unknown object key")
expect("scene", {"objects": [{"type": "teapot"}]}, False, "an unknown object type")
expect("scene", {"materials": [{"name": "m", "filter": "anisotropic"}]}, False, "an unknown filter")
expect("suite", {"cases": []}, False, "a suite without cases")
expect("suite", {"cases": [{"name": "a b", "scene": "s"}]}, False, "a case name with a space")
expect("suite", {"cases": [{"name": "a", "scene": "s", "fail": {"rmse": "0.1"}}]}, False, "a metric threshold as text")
expect("suite", {"cases": [{"name": "a", "scene": "s", "fail": {"time.raster.total": "1.3x"}}]}, True, "a ratio gate")

with tempfile.TemporaryDirectory() as out:
    subprocess.run([binary, "run", "fig15_11_shadow_mapping", "--set", "camera.width=48", "--set", "camera.height=32",
                    "--repeat", "1", "-o", out], check=True, capture_output=True)
    report = json.load(open(os.path.join(out, "report.json")))
    expect("report", report, True, "a fresh report.json of fig15_11 (run)")
    broken = dict(report)
    del broken["metrics"]
    expect("report", broken, False, "a report without metrics")
    broken = json.loads(json.dumps(report))
    broken["parameters"]["camera"]["width"] = -3
    expect("report", broken, False, "a report whose resolved camera width is -3")

for f in failures:
    print("FAIL:", f)
print(f"{len(scenes)} scenes, {len(suites)} suites and one report checked; {len(failures)} failures")
sys.exit(1 if failures else 0)
