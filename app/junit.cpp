#include "app/junit.h"

#include "app/report_html.h"

#include <fmt/format.h>

namespace rt {
namespace {

std::string testcase(const std::string& suite, const JUnitCase& c) {
    std::string body;
    if (c.exit_code == 2) body = fmt::format("<failure message=\"thresholds exceeded\">{}</failure>", xml_escape(c.details));
    else if (c.exit_code > 2) body = fmt::format("<error message=\"could not run\">{}</error>", xml_escape(c.details));
    else if (c.exit_code == 1) body = fmt::format("<system-out>WARNING\n{}</system-out>", xml_escape(c.details));
    else body = fmt::format("<system-out>{}</system-out>", xml_escape(c.details));
    return fmt::format("    <testcase classname=\"{}\" name=\"{}\" time=\"{:.3f}\">{}</testcase>\n", xml_escape(suite),
                       xml_escape(c.name), c.seconds, body);
}

} // namespace

std::string xml_escape(const std::string& text) {
    return html_escape(text);  // the same five entities: &#39; is a valid character reference in XML too
}

std::string junit_xml(const std::string& suite, const std::vector<JUnitCase>& cases) {
    int failures = 0, errors = 0;
    double seconds = 0.0;
    std::string body;
    for (const JUnitCase& c : cases) {
        failures += c.exit_code == 2;
        errors += c.exit_code > 2;
        seconds += c.seconds;
        body += testcase(suite, c);
    }
    return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n  <testsuite name=\"{}\" tests=\"{}\" "
                       "failures=\"{}\" errors=\"{}\" time=\"{:.3f}\">\n{}  </testsuite>\n</testsuites>\n",
                       xml_escape(suite), cases.size(), failures, errors, seconds, body);
}

} // namespace rt
