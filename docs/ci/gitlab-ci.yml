# .gitlab-ci.yml: the CI suite on every pipeline, with the golden baseline from the repository; the test report
# (merge request widget and pipeline "Tests" tab) shows the cases and, for those that failed or warned, their
# images through the [[ATTACHMENT|...]] lines. tests/app/test_ci_examples.cpp runs its `rastertruth check` lines.
rastertruth:
  image: debian:12
  script:
    - ./scripts/setup.sh
    - ./build/app/rastertruth check scenes/ci/suite.json --repeat 3 --junit rastertruth-out/junit.xml -o rastertruth-out --baseline scenes/ci/baseline --fail baseline.raster.rmse=1e-5 --fail baseline.truth.rmse=1e-5
  artifacts:
    when: always
    paths:
      - rastertruth-out/
    reports:
      junit: rastertruth-out/junit.xml
