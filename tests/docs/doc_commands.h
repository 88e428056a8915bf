// The commands a Markdown page shows, as the docs test runs them. The conventions (the
// same text is in docs/README.md, for the people writing the pages):
// - A command is a line of a code block, fenced (```) or indented by four spaces or more
//   (also inside a list item), whose first word is `boresight`, `build/boresight` or
//   `make` (a `$ ` prompt before it is dropped). A line ending in `\` continues on the
//   next line. `boresight calibrate: ...` (a word ending in ':' after `boresight`) is
//   output the page quotes, not a command.
// - In a block fenced as ```sh every line is run, in order (mkdir, cp ... between the
//   boresight commands); `#` comment lines are skipped.
// - Inline `code` in prose is a synopsis (DIR, N, [--flag] placeholders) and is not run.
// - A trailing shell comment marks an exception the test obeys and reports:
//   `# not run: REASON` skips the command; `# exit N` expects exit status N (default 0).
#ifndef BORESIGHT_TESTS_DOCS_DOC_COMMANDS_H_
#define BORESIGHT_TESTS_DOCS_DOC_COMMANDS_H_

#include <string>
#include <vector>

namespace boresight::testing {

struct DocCommand {
  enum class Kind { kBoresight, kMake, kShell };
  int line = 0;  // 1-based line of the command's first line in the page
  Kind kind = Kind::kShell;
  std::string text;     // continuation lines joined by a blank, markers removed
  std::string not_run;  // the reason of a `# not run: REASON` marker, else empty
  int exit_code = 0;    // from `# exit N`
};

// The commands of Markdown `text`, in page order.
std::vector<DocCommand> ExtractDocCommands(const std::string& text);

}  // namespace boresight::testing

#endif  // BORESIGHT_TESTS_DOCS_DOC_COMMANDS_H_
