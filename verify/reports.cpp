#include "verify/reports.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/number_format.hpp"
#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"
#include "io/svg_plot.hpp"
#include "io/text_table.hpp"
#include "io/text_wrap.hpp"

namespace vac::verify {
const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::pass:
      return "pass";
    case Outcome::fail:
      return "FAIL";
    case Outcome::known_discrepancy:
      return "discrepancy";
  }
  return "?";
}

namespace {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

int count(const VerificationRun& run, Outcome o) {
  int n = 0;
  for (const auto& r : run.results) n += r.outcome == o;
  return n;
}

// A Markdown table cell: '|' would end the cell, a newline the row.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

std::string html_escape(const std::string& s) { return xml_escape(s); }

std::string anchor_of(const std::string& name) {
  std::string a = "s-";
  for (char c : name) a += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return a;
}

std::string reference_of(const CheckResult& r) {
  return r.expected_text.empty() ? significant(r.expected, 8) : r.expected_text;
}

// A result's verdict in words, the same in every report: a threshold as "at least 0.8"; a measured
// deviation (its reference is 0) as one, relative where its unit is a fraction ("of the largest force");
// otherwise the value against its reference with the deviation and the tolerance.
// The table cells of a result: a threshold check's reference reads "at least 0.8", with no deviation
// and no tolerance (it has none).
std::string reference_cell(const CheckResult& r) { return r.above ? "at least " + reference_of(r) : reference_of(r); }
std::string deviation_cell(const CheckResult& r) { return r.above ? "–" : significant(r.deviation(), 3); }
std::string tolerance_cell(const CheckResult& r) {
  return r.above ? "–" : significant(r.tolerance, 3) + (r.unit.empty() ? "" : " " + r.unit);
}

std::string verdict_of(const CheckResult& r, int digits = 6) {
  const std::string unit = r.unit.empty() ? "" : " " + r.unit;
  if (r.above) return significant(r.got, digits) + " (at least " + reference_of(r) + unit + ")";
  if (r.expected == 0 && r.expected_text.empty()) {
    const bool relative = r.unit.rfind("of ", 0) == 0;
    return std::string(relative ? "relative deviation " : "deviation ") + significant(r.got, 3) + " (tolerance " +
           significant(r.tolerance, 3) + unit + ")";
  }
  return significant(r.got, digits) + " against " + reference_of(r) + " (deviation " + significant(r.deviation(), 3) +
         ", tolerance " + significant(r.tolerance, 3) + unit + ")";
}

// Where the time went: every scenario's checks with their wall times, the runs each made and the runs it
// took from the cache (made, and paid for, by an earlier check). A scenario's checks add up to its own
// time but for its validation; on several workers the scenarios' times add up to more than the wall time.
std::string timing_markdown(const VerificationRun& run) {
  std::ostringstream md;
  md << "## Where the time goes\n\n"
     << count_of(static_cast<std::size_t>(run.scenarios_run), "scenario", "scenarios") << " on "
     << count_of(static_cast<std::size_t>(run.jobs), "worker", "workers") << ": " << significant(run.seconds, 3)
     << " s of wall time; the scenarios' own times add up to " << significant(run.scenario_seconds(), 3)
     << " s. A run reused from the cache costs the check that reuses it nothing: its time is listed where it was "
        "made.\n\n"
     << "| scenario | check | wall (s) | runs made | their time (s) | runs reused | their time where made (s) |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const CheckTiming& t : run.check_timings)
    md << "| " << t.scenario << " | " << t.check << " | " << significant(t.seconds, 3) << " | " << t.runs_made << " | "
       << significant(t.made_seconds, 3) << " | " << t.runs_reused << " | " << significant(t.reused_seconds, 3)
       << " |\n";
  // The costliest runs, for a reader deciding what to speed up.
  std::vector<const RunRecord*> runs;
  for (const RunRecord& r : run.runs) runs.push_back(&r);
  std::stable_sort(runs.begin(), runs.end(),
                   [](const RunRecord* a, const RunRecord* b) { return a->seconds > b->seconds; });
  if (runs.size() > 10) runs.resize(10);
  if (!runs.empty()) {
    md << "\nThe ten costliest runs:\n\n| run | wall (s) | made by | reused |\n|---|---|---|---|\n";
    for (const RunRecord* r : runs)
      md << "| " << r->what << " | " << significant(r->seconds, 3) << " | " << r->scenario << ", " << r->check << " | "
         << r->reuses << " |\n";
  }
  return md.str();
}

void write_markdown(const VerificationRun& run, std::ostream& out) {
  out << "# vacuumatics verification report\n\n"
      << count(run, Outcome::pass) << " checks pass, " << count(run, Outcome::fail) << " fail, "
      << count(run, Outcome::known_discrepancy) << " are known discrepancies; " << run.input_errors.size()
      << " scenario files are broken. Wall time " << significant(run.seconds, 3) << " s.\n\n"
      << "Tolerance policy: a tabulated value matches when the computed value lies within half a unit of its "
         "last printed digit. Anything outside is a discrepancy, shown with its size; none is widened.\n\n";
  for (const ScenarioSummary& sc : run.scenarios) {
    out << "\n## " << sc.name << ": " << sc.title << "\n\n"
        << (sc.source.empty() ? "" : "Source: " + sc.source + ". ") << "File " << sc.file.filename().string() << ", "
        << significant(sc.seconds, 3) << " s.\n\n| check | item | outcome | computed | "
        << "reference | deviation | tolerance | note |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : run.results)
      if (r.scenario == sc.name)
        out << "| " << cell(r.check) << " | " << cell(r.item) << " | " << outcome_name(r.outcome) << " | "
            << significant(r.got, 8) << " | " << cell(reference_cell(r)) << " | " << deviation_cell(r) << " | "
            << cell(tolerance_cell(r)) << " | " << cell(r.note) << " |\n";
    for (std::size_t k = sc.first_markdown; k < sc.first_markdown + sc.markdown_count; ++k)
      out << '\n' << run.markdown[k] << '\n';
    for (std::size_t k = sc.first_figure; k < sc.first_figure + sc.figure_count; ++k)
      out << "\n![" << run.figures[k].title << "](" << run.figures[k].name << ".svg)\n";
  }
  if (!run.input_errors.empty()) {
    out << "\n## Broken scenario files\n\n";
    for (const auto& e : run.input_errors) out << "- " << e.message << '\n';
  }
  out << '\n' << timing_markdown(run);
}

// The Markdown the checks write (headings, paragraphs, "- " lists, pipe tables), as HTML.
std::string markdown_to_html(const std::string& md) {
  std::ostringstream html;
  std::istringstream in(md);
  std::string line;
  bool in_table = false, in_list = false, header_row = false;
  auto split_cells = [](const std::string& row) {
    std::vector<std::string> cells;
    std::string current;
    for (std::size_t i = 1; i + 1 < row.size(); ++i) {
      if (row[i] == '\\' && row[i + 1] == '|')
        current += '|', ++i;
      else if (row[i] == '|')
        cells.push_back(current), current.clear();
      else
        current += row[i];
    }
    cells.push_back(current);
    for (auto& c : cells) {
      const auto a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
      c = a == std::string::npos ? "" : c.substr(a, b - a + 1);
    }
    return cells;
  };
  auto close = [&] {
    if (in_table) html << "</table>\n";
    if (in_list) html << "</ul>\n";
    in_table = in_list = false;
  };
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) == 0) {
      if (line.find("|---") == 0) continue;
      if (!in_table) close(), html << "<table>\n", in_table = true, header_row = true;
      html << "<tr>";
      for (const auto& c : split_cells(line))
        html << (header_row ? "<th>" : "<td>") << html_escape(c) << (header_row ? "</th>" : "</td>");
      html << "</tr>\n";
      header_row = false;
    } else if (line.rfind("- ", 0) == 0) {
      if (!in_list) close(), html << "<ul>\n", in_list = true;
      html << "<li>" << html_escape(line.substr(2)) << "</li>\n";
    } else if (line.rfind("#", 0) == 0) {
      close();
      const std::size_t level = line.find_first_not_of('#');
      html << "<h" << level + 1 << ">" << html_escape(line.substr(level + 1)) << "</h" << level + 1 << ">\n";
    } else if (line.empty()) {
      close();
    } else {
      close();
      html << "<p>" << html_escape(line) << "</p>\n";
    }
  }
  close();
  return html.str();
}

// One self-contained page: the failures and discrepancies first, a table of contents, then every
// scenario with its results, sections and figures (inline SVG, no other file needed).
void write_html(const VerificationRun& run, const std::vector<std::string>& svgs, std::ostream& out) {
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>vacuumatics verification "
         "report</title>\n"
      << "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}"
         "table{border-collapse:collapse;margin:0.6em 0;font-size:0.9em}td,th{border:1px solid #ccc;padding:3px 6px;"
         "vertical-align:top}th{background:#f3f3f3}.pass{color:#2a7d2a}.FAIL{color:#b00020;font-weight:bold}"
         ".discrepancy{color:#a05a00;font-weight:bold}.box{border-left:4px solid #b00020;padding:0.3em "
         "1em;background:#fff4f4}"
         ".known{border-left-color:#a05a00;background:#fff9ef}figure{margin:1em 0}svg{max-width:100%;height:auto}"
         "nav ul{columns:2}</style></head><body>\n<h1>vacuumatics verification report</h1>\n<p>"
      << count(run, Outcome::pass) << " checks pass, " << count(run, Outcome::fail) << " fail, "
      << count(run, Outcome::known_discrepancy) << " are known discrepancies, " << run.input_errors.size()
      << " scenario files are broken; " << run.scenarios_run << " scenarios in " << significant(run.seconds, 3)
      << " s.</p>\n";
  const bool failures = count(run, Outcome::fail) > 0 || !run.input_errors.empty();
  out << "<h2 id=\"first\">" << (failures ? "Failures and discrepancies" : "Discrepancies") << "</h2>\n";
  for (const auto& e : run.input_errors)
    out << "<div class=\"box\"><b>broken scenario</b>: " << html_escape(e.message) << "</div>\n";
  for (Outcome o : {Outcome::fail, Outcome::known_discrepancy})
    for (const auto& r : run.results)
      if (r.outcome == o)
        out << "<div class=\"box" << (o == Outcome::known_discrepancy ? " known" : "") << "\"><p><span class=\""
            << outcome_name(o) << "\">" << outcome_name(o) << "</span> <a href=\"#" << anchor_of(r.scenario) << "\">"
            << html_escape(r.scenario) << "</a>: " << html_escape(r.item) << ": " << html_escape(verdict_of(r, 8))
            << "</p><p>" << html_escape(r.note) << "</p></div>\n";
  if (!failures && count(run, Outcome::known_discrepancy) == 0) out << "<p>None.</p>\n";
  out << "<nav><h2>Contents</h2><ul>\n";
  for (const ScenarioSummary& sc : run.scenarios)
    out << "<li><a href=\"#" << anchor_of(sc.name) << "\">" << html_escape(sc.name) << "</a>: " << html_escape(sc.title)
        << "</li>\n";
  out << "</ul></nav>\n";
  for (const ScenarioSummary& sc : run.scenarios) {
    out << "<h2 id=\"" << anchor_of(sc.name) << "\">" << html_escape(sc.name) << ": " << html_escape(sc.title)
        << "</h2>\n<p>" << (sc.source.empty() ? "" : "Source: " + html_escape(sc.source) + ". ") << "File "
        << html_escape(sc.file.filename().string()) << ", " << significant(sc.seconds, 3)
        << " s.</p>\n<table><tr><th>check</th><th>item</th><th>outcome</th><th>computed</th>"
           "<th>reference</th><th>deviation</th><th>tolerance</th><th>note</th></tr>\n";
    for (const auto& r : run.results)
      if (r.scenario == sc.name)
        out << "<tr><td>" << html_escape(r.check) << "</td><td>" << html_escape(r.item) << "</td><td class=\""
            << outcome_name(r.outcome) << "\">" << outcome_name(r.outcome) << "</td><td>" << significant(r.got, 8)
            << "</td><td>" << html_escape(reference_cell(r)) << "</td><td>" << deviation_cell(r) << "</td><td>"
            << html_escape(tolerance_cell(r)) << "</td><td>" << html_escape(r.note) << "</td></tr>\n";
    out << "</table>\n";
    for (std::size_t k = sc.first_markdown; k < sc.first_markdown + sc.markdown_count; ++k)
      out << markdown_to_html(run.markdown[k]);
    for (std::size_t k = sc.first_figure; k < sc.first_figure + sc.figure_count; ++k) {
      const std::string& svg = svgs[k];
      const std::size_t start = svg.find("<svg");  // inline: without the XML declaration
      out << "<figure>" << (start == std::string::npos ? svg : svg.substr(start)) << "<figcaption>"
          << html_escape(run.figures[k].title) << "</figcaption></figure>\n";
    }
  }
  out << markdown_to_html(timing_markdown(run)) << "</body></html>\n";
}

}  // namespace

void print_table(const VerificationRun& run, std::ostream& out) {
  io::TextTable t;
  for (auto [h, u] : {std::pair{"scenario", ""},
                      {"check", ""},
                      {"item", ""},
                      {"outcome", ""},
                      {"computed", ""},
                      {"reference", ""},
                      {"deviation", ""},
                      {"tolerance", ""},
                      {"unit", ""}})
    t.add_column(h, u);
  for (const auto& r : run.results) {
    t.add_row({r.scenario, r.check, r.item, outcome_name(r.outcome), significant(r.got), reference_cell(r),
               deviation_cell(r), r.above ? "–" : significant(r.tolerance, 3), r.above ? "" : r.unit});
  }
  t.print(out);
}

void print_summary(const VerificationRun& run, std::ostream& out) {
  // One line per scenario, in 100 columns; then every failure and discrepancy in a line or two.
  io::TextTable t;
  for (auto [h, u] :
       {std::pair{"scenario", ""}, {"checks", ""}, {"pass", ""}, {"FAIL", ""}, {"discrepancy", ""}, {"time", "[s]"}})
    t.add_column(h, u);
  for (const ScenarioSummary& s : run.scenarios) {
    int n = 0, pass = 0, fail = 0, known = 0;
    for (const auto& r : run.results)
      if (r.scenario == s.name)
        ++n, pass += r.outcome == Outcome::pass, fail += r.outcome == Outcome::fail,
            known += r.outcome == Outcome::known_discrepancy;
    t.add_row({s.name, std::to_string(n), std::to_string(pass), std::to_string(fail), std::to_string(known),
               significant(s.seconds, 3)});
  }
  t.print(out);
  for (const auto& r : run.results) {
    if (r.outcome == Outcome::pass) continue;
    out << io::wrapped(std::string(outcome_name(r.outcome)) + ": " + r.scenario + ", " + r.item + ": " + verdict_of(r),
                       io::terminal_width, "    ", 2);
    if (!r.note.empty()) out << io::wrapped("    " + r.note, io::terminal_width, "    ", 2);
  }
  for (const auto& e : run.input_errors) out << io::wrapped("input error: " + e.message, io::terminal_width, "    ", 3);
  out << count(run, Outcome::pass) << " passed, " << count(run, Outcome::fail) << " failed, "
      << count_of(static_cast<std::size_t>(count(run, Outcome::known_discrepancy)), "known discrepancy",
                  "known discrepancies")
      << ", " << count_of(run.input_errors.size(), "broken scenario", "broken scenarios") << "; "
      << count_of(static_cast<std::size_t>(run.scenarios_run), "scenario", "scenarios") << " in "
      << significant(run.seconds, 3) << " s" << (run.jobs > 1 ? " on " + std::to_string(run.jobs) + " workers" : "")
      << "\n";
}

void write_reports(const VerificationRun& run, output::OutputDirectory& directory) {
  io::write_file_atomically(directory.file("report.md"), [&](std::ostream& out) { write_markdown(run, out); });
  // The figures first: report.html inlines them.
  std::vector<std::string> svgs;
  for (const auto& f : run.figures) {
    std::ostringstream svg;
    io::render_svg_plot(f, svg);
    svgs.push_back(svg.str());
    io::write_file_atomically(directory.file(f.name + ".svg"), [&](std::ostream& out) { out << svgs.back(); });
  }
  io::write_file_atomically(directory.file("report.html"), [&](std::ostream& out) { write_html(run, svgs, out); });
  io::write_file_atomically(directory.file("report.json"), [&](std::ostream& out) {
    io::JsonWriter w(out);
    w.begin_object().field("seconds", run.seconds).field("scenarios_run", run.scenarios_run).field("jobs", run.jobs);
    w.key("check_timings").begin_array();
    for (const CheckTiming& t : run.check_timings)
      w.begin_object()
          .field("scenario", t.scenario)
          .field("check", t.check)
          .field("seconds", t.seconds)
          .field("runs_made", t.runs_made)
          .field("made_seconds", t.made_seconds)
          .field("runs_reused", t.runs_reused)
          .field("reused_seconds", t.reused_seconds)
          .end_object();
    w.end_array();
    w.key("results").begin_array();
    for (const auto& r : run.results) {
      w.begin_object()
          .field("scenario", r.scenario)
          .field("check", r.check)
          .field("item", r.item)
          .field("outcome", outcome_name(r.outcome))
          .field("computed", r.got)
          .field("reference", r.expected)
          .field("reference_as_printed", r.expected_text)
          .field("deviation", r.deviation())
          .field("tolerance", r.tolerance)
          .field("unit", r.unit)
          .field("note", r.note)
          .field("seconds", r.seconds)
          .field("timing", r.timing)
          .end_object();
    }
    w.end_array();
    w.key("figures").begin_array();
    for (const auto& f : run.figures) {
      w.begin_object()
          .field("name", f.name)
          .field("title", f.title)
          .field("x_label", f.x_label)
          .field("y_label", f.y_label)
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
        const std::string detail = verdict_of(*r, 10);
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
