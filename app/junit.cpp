#include "app/junit.h"

#include "app/report_html.h"

#include <fmt/format.h>

namespace rt {
namespace {

std::string attachment_lines(const JUnitCase& c) {
    std::string out;
    for (const std::string& path : c.attachments) out += "[[ATTACHMENT|" + path + "]]\n";
    return out;
}

// The element that carries the verdict, empty for a pass.
std::string verdict_element(const JUnitCase& c) {
    const std::string message = xml_escape(first_line(c.details, "see system-out"));
    if (c.exit_code == 2) return fmt::format("<failure message=\"{}\">{}</failure>", message, xml_escape(c.details));
    if (c.exit_code > 2) return fmt::format("<error message=\"{}\">{}</error>", message, xml_escape(c.details));
    if (c.exit_code == 1) return fmt::format("<skipped message=\"WARNING (the case ran): {}\"/>", message);
    return "";
}

std::string testcase(const std::string& suite, const JUnitCase& c) {
    const std::string out = (c.exit_code == 1 ? "WARNING: a warn threshold was exceeded; the case ran\n" : "") +
                            c.details + attachment_lines(c);
    return fmt::format("    <testcase classname=\"{}\" name=\"{}\" time=\"{:.3f}\">{}<system-out>{}</system-out>"
                       "</testcase>\n",
                       xml_escape(suite), xml_escape(c.name), c.seconds, verdict_element(c), xml_escape(out));
}

} // namespace

std::string xml_escape(const std::string& text) {
    return html_escape(text);  // the same five entities: &#39; is a valid character reference in XML too
}

std::string first_line(const std::string& details, const std::string& fallback) {
    const std::string line = details.substr(0, details.find('\n'));
    return line.empty() ? fallback : line;
}

std::string junit_xml(const std::string& suite, const std::vector<JUnitCase>& cases) {
    int failures = 0, errors = 0, skipped = 0;
    double seconds = 0.0;
    std::string body;
    for (const JUnitCase& c : cases) {
        failures += c.exit_code == 2;
        errors += c.exit_code > 2;
        skipped += c.exit_code == 1;
        seconds += c.seconds;
        body += testcase(suite, c);
    }
    return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n  <testsuite name=\"{}\" tests=\"{}\" "
                       "failures=\"{}\" errors=\"{}\" skipped=\"{}\" time=\"{:.3f}\">\n{}  </testsuite>\n</testsuites>\n",
                       xml_escape(suite), cases.size(), failures, errors, skipped, seconds, body);
}

} // namespace rt
