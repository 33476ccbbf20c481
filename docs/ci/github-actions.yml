# .github/workflows/rastertruth.yml: the CI suite on every push, with the golden baseline from the repository.
# Copy this file there. tests/app/test_ci_examples.cpp runs its `rastertruth check` lines.
name: rastertruth
on: [push, pull_request]
jobs:
  check:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      # the README's set-up: installs the Debian packages, builds Release in build/
      - run: ./scripts/setup.sh
      - run: ./build/app/rastertruth check scenes/ci/suite.json --repeat 3 --junit rastertruth-out/junit.xml -o rastertruth-out --baseline scenes/ci/baseline --fail baseline.raster.rmse=1e-5 --fail baseline.truth.rmse=1e-5
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: rastertruth-out
          path: rastertruth-out
      # shows each case in the run's summary: failures, errors, and warnings as skipped tests with their reason
      - uses: mikepenz/action-junit-report@v4
        if: always()
        with:
          report_paths: rastertruth-out/junit.xml
