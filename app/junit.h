// JUnit XML, the format CI dashboards (GitLab, Jenkins, GitHub's test reporters) read: one <testcase> per suite
// case. What each verdict becomes, chosen for what those dashboards show (docs/ci.md):
// - failure (exit 2): <failure message="..."> with the thresholds that were exceeded;
// - error (exit 3 to 5, a case that could not run or crashed): <error message="...">;
// - warning (exit 1): <skipped message="WARNING: ...">, the one state besides failure and error that GitLab's
//   test report, Jenkins' JUnit plugin and GitHub's JUnit actions all show in their own colour (a <property>
//   is not shown by GitLab); the case did run, and its <system-out> says so;
// - pass: <system-out> with the threshold lines.
// Each case's <system-out> also names its files as [[ATTACHMENT|path]] lines, which GitLab (paths relative to
// the project folder) and Jenkins' attachments plugin show beside the case.
#pragma once

#include <string>
#include <vector>

namespace rt {

struct JUnitCase {
    std::string name;
    double seconds = 0.0;
    int exit_code = 0;    // 0 pass, 1 warning, 2 failure, 3 to 5 error
    std::string details;  // one line per threshold (plain text; escaped on output)
    std::vector<std::string> attachments;  // paths of the case's images, as the user gave the output folder
};

// The whole document: <testsuites><testsuite name tests failures errors skipped time>...</testsuite></testsuites>.
std::string junit_xml(const std::string& suite, const std::vector<JUnitCase>& cases);

// XML text escaping of & < > " '.
std::string xml_escape(const std::string& text);

// The first line of `details` (or `fallback` when empty), for a message attribute.
std::string first_line(const std::string& details, const std::string& fallback);

} // namespace rt
