// JUnit XML, the format CI dashboards (GitLab, Jenkins, GitHub test reporters) read: one <testcase> per suite
// case; a failed case carries <failure>, a warning case <system-out> with a WARNING line (it still passes).
#pragma once

#include <string>
#include <vector>

namespace rt {

struct JUnitCase {
    std::string name;
    double seconds = 0.0;
    int exit_code = 0;    // 0 pass, 1 warning, 2 failure, 3/4 error
    std::string details;  // one line per threshold (plain text; escaped on output)
};

// The whole document: <testsuites><testsuite name tests failures errors time>...</testsuite></testsuites>.
std::string junit_xml(const std::string& suite, const std::vector<JUnitCase>& cases);

// XML text escaping of & < > " '.
std::string xml_escape(const std::string& text);

} // namespace rt
