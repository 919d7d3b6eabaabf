#include "verify/reports.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/number_format.hpp"
#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"
#include "io/text_table.hpp"
#include "io/text_wrap.hpp"

namespace vac::verify {
namespace {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::pass: return "pass";
    case Outcome::fail: return "FAIL";
    case Outcome::known_discrepancy: return "discrepancy";
  }
  return "?";
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

int count(const VerificationRun& run, Outcome o) {
  int n = 0;
  for (const auto& r : run.results) n += r.outcome == o;
  return n;
}

}  // namespace

void print_table(const VerificationRun& run, std::ostream& out) {
  io::TextTable t;
  for (auto [h, u] : {std::pair{"scenario", ""}, {"check", ""}, {"item", ""}, {"outcome", ""}, {"computed", ""},
                      {"reference", ""}, {"deviation", ""}, {"tolerance", ""}, {"unit", ""}})
    t.add_column(h, u);
  for (const auto& r : run.results) {
    t.add_row({r.scenario, r.check, r.item, outcome_name(r.outcome), significant(r.got),
               r.expected_text.empty() ? significant(r.expected) : r.expected_text, significant(r.deviation(), 3),
               significant(r.tolerance, 3), r.unit});
  }
  t.print(out);
}

void print_summary(const VerificationRun& run, std::ostream& out) {
  // One line per scenario, in 100 columns; then every failure and discrepancy in a line or two.
  io::TextTable t;
  for (auto [h, u] : {std::pair{"scenario", ""}, {"checks", ""}, {"pass", ""}, {"FAIL", ""}, {"discrepancy", ""}, {"time", "[s]"}})
    t.add_column(h, u);
  for (const ScenarioSummary& s : run.scenarios) {
    int n = 0, pass = 0, fail = 0, known = 0;
    for (const auto& r : run.results)
      if (r.scenario == s.name) ++n, pass += r.outcome == Outcome::pass, fail += r.outcome == Outcome::fail,
                                 known += r.outcome == Outcome::known_discrepancy;
    t.add_row({s.name, std::to_string(n), std::to_string(pass), std::to_string(fail), std::to_string(known), significant(s.seconds, 3)});
  }
  t.print(out);
  for (const auto& r : run.results) {
    if (r.outcome == Outcome::pass) continue;
    const std::string reference = r.expected_text.empty() ? significant(r.expected) : r.expected_text;
    out << io::wrapped(std::string(outcome_name(r.outcome)) + ": " + r.scenario + ", " + r.item + ": " + significant(r.got) +
                           " against " + reference + " (deviation " + significant(r.deviation(), 3) + ", tolerance " +
                           significant(r.tolerance, 3) + (r.unit.empty() ? "" : " " + r.unit) + ")",
                       io::terminal_width, "    ", 2);
    if (!r.note.empty()) out << io::wrapped("    " + r.note, io::terminal_width, "    ", 2);
  }
  for (const auto& e : run.input_errors) out << io::wrapped("input error: " + e.message, io::terminal_width, "    ", 3);
  out << count(run, Outcome::pass) << " passed, " << count(run, Outcome::fail) << " failed, "
      << count_of(static_cast<std::size_t>(count(run, Outcome::known_discrepancy)), "known discrepancy", "known discrepancies")
      << ", " << count_of(run.input_errors.size(), "broken scenario", "broken scenarios") << "; "
      << count_of(static_cast<std::size_t>(run.scenarios_run), "scenario", "scenarios") << " in " << significant(run.seconds, 3)
      << " s\n";
}

void write_reports(const VerificationRun& run, output::OutputDirectory& directory) {
  io::write_file_atomically(directory.file("report.md"), [&](std::ostream& out) {
    out << "# vacuumatics verification report\n\n"
        << count(run, Outcome::pass) << " checks pass, " << count(run, Outcome::fail) << " fail, "
        << count(run, Outcome::known_discrepancy) << " are known discrepancies; " << run.input_errors.size()
        << " scenario files are broken. Wall time " << significant(run.seconds, 3) << " s.\n\n"
        << "Tolerance policy: a tabulated value matches when the computed value lies within half a unit of its "
           "last printed digit. Anything outside is a discrepancy, shown with its size; none is widened.\n\n";
    std::string scenario;
    for (const auto& r : run.results) {
      if (r.scenario != scenario) {
        scenario = r.scenario;
        out << "\n## " << scenario;
        for (const auto& sc : run.scenarios)
          if (sc.name == scenario)
            out << ": " << sc.title << "\n\n" << (sc.source.empty() ? "" : "Source: " + sc.source + ". ") << "File "
                << sc.file.filename().string() << ", " << significant(sc.seconds, 3) << " s.";
        out << "\n\n| check | item | outcome | computed | reference | deviation | tolerance | "
               "note |\n|---|---|---|---|---|---|---|---|\n";
      }
      out << "| " << r.check << " | " << r.item << " | " << outcome_name(r.outcome) << " | " << significant(r.got, 8)
          << " | " << (r.expected_text.empty() ? significant(r.expected, 8) : r.expected_text) << " | "
          << significant(r.deviation(), 3) << " | " << significant(r.tolerance, 3) << " " << r.unit << " | " << r.note << " |\n";
    }
    for (const std::string& section : run.markdown) out << '\n' << section << '\n';
    if (!run.figures.empty()) out << "\n## Figures\n\n";
    for (const auto& f : run.figures) out << "![" << f.title << "](" << f.name << ".svg)\n\n";
    if (!run.input_errors.empty()) {
      out << "\n## Broken scenario files\n\n";
      for (const auto& e : run.input_errors) out << "- " << e.message << '\n';
    }
  });
  io::write_file_atomically(directory.file("report.json"), [&](std::ostream& out) {
    io::JsonWriter w(out);
    w.begin_object().field("seconds", run.seconds).field("scenarios_run", run.scenarios_run);
    w.key("results").begin_array();
    for (const auto& r : run.results) {
      w.begin_object()
          .field("scenario", r.scenario).field("check", r.check).field("item", r.item)
          .field("outcome", outcome_name(r.outcome)).field("computed", r.got).field("reference", r.expected)
          .field("reference_as_printed", r.expected_text).field("deviation", r.deviation())
          .field("tolerance", r.tolerance).field("unit", r.unit).field("note", r.note).field("seconds", r.seconds)
          .field("timing", r.timing)
          .end_object();
    }
    w.end_array();
    w.key("figures").begin_array();
    for (const auto& f : run.figures) {
      w.begin_object().field("name", f.name).field("title", f.title).field("x_label", f.x_label).field("y_label", f.y_label)
          .field("timing", f.timing);
      w.key("series").begin_array();
      for (const auto& ser : f.series) {
        w.begin_object().field("label", ser.label).key("x").begin_array();
        for (double v : ser.x) w.value(v);
        w.end_array().key("y").begin_array();
        for (double v : ser.y) w.value(v);
        w.end_array().end_object();
      }
      w.end_array().end_object();
    }
    w.end_array();
    w.key("markdown_sections").begin_array();
    for (const auto& m : run.markdown) w.value(m);
    w.end_array();
    w.key("input_errors").begin_array();
    for (const auto& e : run.input_errors) w.value(e.message);
    w.end_array().end_object();
    out << '\n';
  });
  for (const auto& f : run.figures)
    io::write_file_atomically(directory.file(f.name + ".svg"), [&](std::ostream& out) { io::render_svg_plot(f, out); });
  io::write_file_atomically(directory.file("junit.xml"), [&](std::ostream& out) {
    std::map<std::string, std::vector<const CheckResult*>> by_scenario;
    for (const auto& r : run.results) by_scenario[r.scenario].push_back(&r);
    const int failures = count(run, Outcome::fail) + static_cast<int>(run.input_errors.size());
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"vacuumatics verify\" tests=\""
        << run.results.size() + run.input_errors.size() << "\" failures=\"" << failures << "\" time=\"" << run.seconds
        << "\">\n";
    for (const auto& [scenario, results] : by_scenario) {
      int f = 0;
      for (const auto* r : results) f += r->outcome == Outcome::fail;
      out << "  <testsuite name=\"" << xml_escape(scenario) << "\" tests=\"" << results.size() << "\" failures=\"" << f
          << "\">\n";
      for (const auto* r : results) {
        out << "    <testcase classname=\"" << xml_escape(scenario + "." + r->check) << "\" name=\""
            << xml_escape(r->item) << "\" time=\"" << r->seconds << "\">";
        const std::string detail = "computed " + significant(r->got, 10) + ", reference " +
                                   (r->expected_text.empty() ? significant(r->expected, 10) : r->expected_text) +
                                   ", deviation " + significant(r->deviation(), 3) + ", tolerance " + significant(r->tolerance, 3) +
                                   " " + r->unit;
        if (r->outcome == Outcome::fail) {
          out << "<failure message=\"" << xml_escape(detail) << "\">" << xml_escape(r->note) << "</failure>";
        } else if (r->outcome == Outcome::known_discrepancy) {
          out << "<system-out>" << xml_escape("known discrepancy: " + detail + ". " + r->note) << "</system-out>";
        }
        out << "</testcase>\n";
      }
      out << "  </testsuite>\n";
    }
    if (!run.input_errors.empty()) {
      out << "  <testsuite name=\"scenario-files\" tests=\"" << run.input_errors.size() << "\" failures=\""
          << run.input_errors.size() << "\">\n";
      for (const auto& e : run.input_errors)
        out << "    <testcase classname=\"scenario-files\" name=\"" << xml_escape(e.file.filename().string())
            << "\"><failure message=\"" << xml_escape(e.message) << "\"/></testcase>\n";
      out << "  </testsuite>\n";
    }
    out << "</testsuites>\n";
  });
}

}  // namespace vac::verify
