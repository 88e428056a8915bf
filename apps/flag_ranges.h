// The accepted range of every numeric flag of `boresight`, in one table (flag_ranges.cc),
// checked wherever a flag gets a value: the command line and flagfiles (apps/main.cc),
// a rows file's per-row flags (apps/row_flags.cc) and plan's --sweep values. A double is
// always finite; a sigma has a floor (1e-6 of its unit, as the set's readers have) so
// that its weight cannot overflow; an upper limit bounds the memory or time a flag can
// ask for. Rules between flags (--pitch_from_deg vs --pitch_to_deg, trace rows from
// --fuzzy_passes and the set's images) stay with the code that knows both.
// No gflags here: the table is data, shared with the tests and docs/flags.md's test.
#ifndef BORESIGHT_APPS_FLAG_RANGES_H_
#define BORESIGHT_APPS_FLAG_RANGES_H_

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace boresight::app {

enum class FlagKind { kInteger, kNumber };  // int32/int64/uint64, double

struct FlagRange {
  const char* name;
  FlagKind kind;
  double min;  // -inf / +inf: no bound on that side
  double max;
  bool min_inclusive = true;
  bool max_inclusive = true;
  // A value outside [min, max] with its own meaning ("0 = off"), if any.
  std::optional<double> special = std::nullopt;
  const char* special_meaning = "";
  // Why the limit (said after the expected range in the message); "" when obvious.
  const char* why = "";
};

constexpr double kNoBound = std::numeric_limits<double>::infinity();

// Every numeric flag of the binary, sorted by name.
const std::vector<FlagRange>& FlagRanges();

// The entry of flag `name`, or nullptr.
const FlagRange* FindFlagRange(const std::string& name);

// What a value must be, as in "expected ...": "a finite number in (0, 1000]",
// "0 (off) or a finite number in [2, 1000000]", "an integer in [1, 100000]".
std::string ExpectedText(const FlagRange& range);

// "" when `value` (a flag's text, already parsed by gflags as its type) is acceptable
// for flag `name` (or `name` has no entry); else the one-line reason,
// "--name: expected <ExpectedText>, found <value as written> (<why>)".
std::string CheckFlagValue(const std::string& name, const std::string& value);

// A bound for messages and docs: integers as integers ("200000"), other values as the
// shortest decimal that reads back ("1e-06", "0.016666666666666666").
std::string BoundText(double value);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_FLAG_RANGES_H_
