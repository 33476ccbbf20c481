"""docs/schema/*.json against what rastertruth reads and writes, with a JSON Schema validator (Debian's
python3-jsonschema): every shipped scene and suite validates, a fresh report.json validates (its resolved
"parameters" against the scene schema), broken documents do not, docs/schema/scene.json is what
`rastertruth schema scene` prints (the schema tables and the file in step), and docs/scene-format.md's tables
name every key of the scene schema with its default (the prose and the tables in step).

Usage: validate_schemas.py RASTERTRUTH_BINARY SOURCE_DIR. Exit 77 (CTest's skip) without jsonschema."""
import glob
import json
import os
import re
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


def rendered(value):
    """A default as docs/scene-format.md writes it in backticks: 0.1, 512, "bilinear", [0, 1, 5], true, null."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return str(int(value)) if float(value).is_integer() else repr(float(value))
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, list):
        return "[" + ", ".join(rendered(v) for v in value) + "]"
    return "null" if value is None else None


def schema_keys(schema, path):
    """(key path, property schema) of every property, into objects, arrays (N) and typed variants."""
    for variant in schema.get("anyOf", []):
        yield from schema_keys(variant, path)
    for key, prop in schema.get("properties", {}).items():
        if not (key == "type" and "const" in prop):
            yield path + [key], prop
        yield from schema_keys(prop, path + [key])
    if isinstance(schema.get("items"), dict):
        yield from schema_keys(schema["items"], path + ["N"])


table_rows = [line for line in open(os.path.join(source, "docs", "scene-format.md")) if line.startswith("|")]
checked_keys = 0
for path, prop in schema_keys(schemas["scene"], []):
    key = re.escape(path[-1])
    # `key`, `section.key`, `.key.` (a row naming several) or `key.sub` (a nested section's own rows)
    pattern = re.compile(rf"`([\w.]*\.)?{key}(\.[\w.]*)?`")
    rows = [r for r in table_rows if pattern.search(r)]
    checked_keys += 1
    if not rows:
        failures.append(f"docs/scene-format.md has no table row for {'.'.join(path)}")
        continue
    default = rendered(prop.get("default")) if "default" in prop and path != ["name"] else None
    if default is not None and not isinstance(prop["default"], dict) and not any(f"`{default}`" in r for r in rows):
        failures.append(f"docs/scene-format.md: the row of {'.'.join(path)} does not give its default `{default}`")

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
print(f"{len(scenes)} scenes, {len(suites)} suites, one report and {checked_keys} documented keys checked; "
      f"{len(failures)} failures")
sys.exit(1 if failures else 0)
