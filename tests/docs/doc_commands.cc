// Extracting the commands of a Markdown page (conventions in doc_commands.h): a small
// line scanner, enough for the pages of this repository, not a CommonMark parser.
#include "tests/docs/doc_commands.h"

#include <regex>
#include <sstream>

namespace boresight::testing {
namespace {

std::string TrimLeft(const std::string& s) {
  const size_t from = s.find_first_not_of(" \t");
  return from == std::string::npos ? "" : s.substr(from);
}

std::string TrimRight(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.pop_back();
  return s;
}

bool IsFence(const std::string& line, std::string* info) {
  const std::string t = TrimLeft(line);
  if (line.size() - t.size() > 3 || (t.rfind("```", 0) != 0 && t.rfind("~~~", 0) != 0))
    return false;
  *info = TrimRight(t.substr(3));
  return true;
}

bool IsIndented(const std::string& line) {
  return line.rfind("    ", 0) == 0 || line.rfind("\t", 0) == 0;
}

// The first two words of a command line, for classifying it.
void FirstWords(const std::string& text, std::string* first, std::string* second) {
  std::istringstream in(text);
  in >> *first >> *second;
}

// Removes the `# not run: REASON` and `# exit N` markers from the end of the command.
void TakeMarkers(DocCommand* c) {
  static const std::regex kNotRun(R"(\s*#\s*not run:\s*(.*)$)");
  static const std::regex kExit(R"(\s*#\s*exit\s+([0-9]+)\s*$)");
  std::smatch m;
  if (std::regex_search(c->text, m, kNotRun)) {
    c->not_run = TrimRight(m[1].str());
    if (c->not_run.empty()) c->not_run = "(no reason given)";
    c->text = c->text.substr(0, m.position(0));
  } else if (std::regex_search(c->text, m, kExit)) {
    c->exit_code = std::stoi(m[1].str());
    c->text = c->text.substr(0, m.position(0));
  }
}

}  // namespace

std::vector<DocCommand> ExtractDocCommands(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(TrimRight(line));

  std::vector<DocCommand> commands;
  bool fenced = false, script = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string info;
    if (IsFence(lines[i], &info)) {
      script = !fenced && (info == "sh" || info == "bash" || info == "shell");
      fenced = !fenced;
      continue;
    }
    if (!fenced && !IsIndented(lines[i])) continue;
    DocCommand c;
    c.line = static_cast<int>(i) + 1;
    c.text = TrimLeft(lines[i]);
    if (c.text.rfind("$ ", 0) == 0) c.text = c.text.substr(2);
    // A continued line takes the next ones of the same block.
    while (!c.text.empty() && c.text.back() == '\\' && i + 1 < lines.size() &&
           !IsFence(lines[i + 1], &info)) {
      c.text.pop_back();
      c.text = TrimRight(c.text) + " " + TrimLeft(lines[++i]);
    }
    std::string first, second;
    FirstWords(c.text, &first, &second);
    if (first == "boresight" || first == "build/boresight") {
      if (second.empty() || second.back() == ':') continue;  // quoted output
      c.kind = DocCommand::Kind::kBoresight;
    } else if (first == "make") {
      c.kind = DocCommand::Kind::kMake;
    } else if (script && !first.empty() && first[0] != '#') {
      c.kind = DocCommand::Kind::kShell;
    } else {
      continue;
    }
    TakeMarkers(&c);
    c.text = TrimRight(c.text);
    commands.push_back(std::move(c));
  }
  return commands;
}

}  // namespace boresight::testing
