// The FileStorage forms: yaml-cpp and nlohmann-json parse, each parse is turned into one
// small tree (FsNode) and the checks of the calibration are written once, on that tree.
// Lines are 1-based; JSON nodes carry none (nlohmann-json keeps no positions), so JSON
// messages name a line only for a syntax error (from the parser's byte offset).
#include "io/opencv_camera.h"

#include <yaml-cpp/depthguard.h>  // YAML::DeepRecursion, not in yaml.h
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>
#include <vector>

#include "io/csv_table.h"
#include "io/number_format.h"

namespace boresight::io {
namespace {

namespace fs = std::filesystem;

// yaml-cpp's resolution of OpenCV's `!!opencv-matrix` (the "!!" handle is YAML's own).
constexpr char kYamlMatrixTag[] = "tag:yaml.org,2002:opencv-matrix";

// Maps and lists nested deeper than this are refused before they are walked: a
// calibration nests three deep, and the tree below is built by recursion (a file of
// nested brackets must end in a message, not a stack overflow).
constexpr int kMaxNesting = 100;
constexpr char kTooDeep[] =
    "at most 100 levels of nested maps and lists (a calibration has 3)";
// Only the values of these keys are walked (a calibration tool's other keys, such as
// per-view image points, may be large and are not ours to check); and at most this
// many nodes of them: YAML aliases can repeat a node without bound (a few lines of
// nested aliases name billions of values).
const char* const kKeys[] = {"image_width", "image_height", "camera_matrix",
                             "distortion_coefficients"};
constexpr int kMaxNodes = 100000;

bool IsKey(const std::string& key) {
  return std::find(std::begin(kKeys), std::end(kKeys), key) != std::end(kKeys);
}

// One node of the parsed file, whichever parser read it.
struct FsNode {
  enum class Kind { kMap, kSequence, kNumber, kText, kOther };
  Kind kind = Kind::kOther;
  std::string text;      // as written: the number, the text, or what it is ("null")
  bool quoted = false;   // kText: a quoted YAML scalar or a JSON string
  double number = 0.0;   // kNumber; non-finite for YAML's .inf / .nan (refused later)
  bool integer = false;  // kNumber written without a fraction or exponent
  std::string tag;       // YAML's explicit tag, resolved; "" when none
  int line = 0;          // 0: the parser gives none
  std::vector<std::string> keys;  // kMap, in file order, each once
  std::vector<FsNode> values;     // kMap: the value of keys[i]; kSequence: the items
};

std::string Where(const std::string& path, int line) {
  return line > 0 ? path + ":" + std::to_string(line) : path;
}

// A resolved tag as the file spelled it: "!!name" for YAML's own handle.
std::string ShownTag(const std::string& tag) {
  const std::string yaml = "tag:yaml.org,2002:";
  return tag.rfind(yaml, 0) == 0 ? "!!" + tag.substr(yaml.size()) : Quote(tag);
}

// What a node is, for "found ...".
std::string Describe(const FsNode& node) {
  switch (node.kind) {
    case FsNode::Kind::kMap:
      return "a map";
    case FsNode::Kind::kSequence:
      return "a list";
    case FsNode::Kind::kNumber:
      return Quote(node.text);
    case FsNode::Kind::kText:
      return node.quoted ? "the string " + Quote(node.text) : Quote(node.text);
    case FsNode::Kind::kOther:
      break;
  }
  return node.text;
}

// A parser's message made one line: it may quote the input's bytes (an escape
// character, a line break) as they were.
std::string OneLine(const std::string& message) {
  std::string out;
  for (const char c : message) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02X", u);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

// The line of `text` that holds byte `offset` (0-based).
int LineOf(const std::string& text, size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

bool IsDigits(std::string_view s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// YAML's spellings of infinity and NaN (OpenCV writes .Inf, -.Inf and .Nan).
bool IsYamlNonFinite(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  return s == ".inf" || s == ".nan";
}

// A plain YAML scalar as a number: a decimal as strtod reads it (std::from_chars, which
// also gives the correctly rounded double), with the '+' YAML allows, or a non-finite
// spelling, kept so that the check can name it. False for anything else.
bool ParseYamlNumber(const std::string& text, double* value, bool* integer) {
  if (IsYamlNonFinite(text)) {
    *value = std::tolower(static_cast<unsigned char>(text.back())) == 'n'
                 ? std::nan("")
                 : (text[0] == '-' ? -HUGE_VAL : HUGE_VAL);
    *integer = false;
    return true;
  }
  std::string_view s = text;
  if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, *value);
  // Out of range is a number too (1e999): kept as infinity, refused as non-finite.
  if (ec == std::errc::result_out_of_range && ptr == end) {
    *value = s[0] == '-' ? -HUGE_VAL : HUGE_VAL;
  } else if (ec != std::errc() || ptr != end) {
    return false;
  }
  *integer = IsDigits(s[0] == '-' ? s.substr(1) : s);
  return true;
}

// --- YAML -------------------------------------------------------------------------

// `budget`: nodes left to walk (kMaxNodes at the root).
bool FromYaml(const YAML::Node& in, const std::string& path, int depth, int* budget,
              FsNode* out, std::string* error) {
  const YAML::Mark mark = in.Mark();
  out->line = mark.is_null() ? 0 : mark.line + 1;
  if (depth >= kMaxNesting && (in.IsMap() || in.IsSequence())) {
    *error = Where(path, out->line) + ": expected " + kTooDeep + ", found more";
    return false;
  }
  if (--*budget < 0) {
    *error = Where(path, out->line) + ": expected at most " + std::to_string(kMaxNodes) +
             " values under the four keys, found more (YAML aliases repeating nodes?)";
    return false;
  }
  // "?" and "!" are yaml-cpp's non-specific tags (untagged plain and quoted nodes).
  const std::string tag = in.Tag();
  out->tag = tag == "?" || tag == "!" ? "" : tag;
  switch (in.Type()) {
    case YAML::NodeType::Map: {
      out->kind = FsNode::Kind::kMap;
      std::map<std::string, int> first_line;
      for (const auto& member : in) {
        const YAML::Node& key = member.first;
        const int key_line = key.Mark().is_null() ? 0 : key.Mark().line + 1;
        if (!key.IsScalar()) {
          *error = Where(path, key_line) + ": expected a key that is text, found a " +
                   (key.IsMap()        ? "map"
                    : key.IsSequence() ? "list"
                                       : "null");
          return false;
        }
        const auto [it, inserted] = first_line.emplace(key.Scalar(), key_line);
        if (!inserted) {
          *error = Where(path, key_line) + ": expected each key once in a map, found " +
                   Quote(key.Scalar()) + " again (first on line " +
                   std::to_string(it->second) + ")";
          return false;
        }
        out->keys.push_back(key.Scalar());
        out->values.emplace_back();
        if (depth == 0 && !IsKey(key.Scalar())) continue;  // read past, kOther
        if (!FromYaml(member.second, path, depth + 1, budget, &out->values.back(), error))
          return false;
      }
      return true;
    }
    case YAML::NodeType::Sequence:
      out->kind = FsNode::Kind::kSequence;
      for (const auto& item : in) {
        out->values.emplace_back();
        if (!FromYaml(item, path, depth + 1, budget, &out->values.back(), error))
          return false;
      }
      return true;
    case YAML::NodeType::Scalar:
      out->text = in.Scalar();
      // A quoted scalar (or one tagged !!str) is text even when it looks like a number:
      // cv::FileStorage reads it as a string too.
      out->quoted = tag == "!" || tag == "tag:yaml.org,2002:str";
      if (!out->quoted && ParseYamlNumber(out->text, &out->number, &out->integer)) {
        out->kind = FsNode::Kind::kNumber;
      } else {
        out->kind = FsNode::Kind::kText;
      }
      return true;
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  out->kind = FsNode::Kind::kOther;
  out->text = "an empty value";
  return true;
}

// OpenCV's YAML header is `%YAML:1.0`, not YAML's `%YAML 1.0`: yaml-cpp reads the
// directive's name as "YAML:1.0", an unknown directive, which YAML says to ignore. So
// the file is parsed as it is, header, `---` (OpenCV 2.x wrote none) and all, and its
// lines keep their numbers; the version is not checked, the content is, key by key.
bool ParseYaml(const std::string& text, const std::string& path, FsNode* root,
               std::string* error) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own guard (its message is only "bad file").
    *error = Where(path, e.mark.is_null() ? 0 : e.mark.line + 1) + ": expected " +
             kTooDeep + ", found more than yaml-cpp parses (" +
             std::to_string(e.depth()) + " levels)";
    return false;
  } catch (const YAML::Exception& e) {
    *error = Where(path, e.mark.is_null() ? 0 : e.mark.line + 1) +
             ": expected YAML (a file that does not start with '{' is read as YAML), "
             "found a syntax error: " +
             OneLine(e.msg);
    return false;
  }
  int budget = kMaxNodes;
  return FromYaml(node, path, 0, &budget, root, error);
}

// --- JSON -------------------------------------------------------------------------

using Json = nlohmann::json;

// As FromYaml (the depth is bounded by the parser's callback); false when the budget
// runs out.
bool FromJson(const Json& in, bool root, int* budget, FsNode* out) {
  if (--*budget < 0) return false;
  switch (in.type()) {
    case Json::value_t::object:
      out->kind = FsNode::Kind::kMap;
      for (const auto& [key, value] : in.items()) {
        out->keys.push_back(key);
        out->values.emplace_back();
        if ((!root || IsKey(key)) && !FromJson(value, false, budget, &out->values.back()))
          return false;
      }
      return true;
    case Json::value_t::array:
      out->kind = FsNode::Kind::kSequence;
      for (const Json& item : in) {
        out->values.emplace_back();
        if (!FromJson(item, false, budget, &out->values.back())) return false;
      }
      return true;
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      out->kind = FsNode::Kind::kNumber;
      out->number = in.get<double>();
      out->integer = !in.is_number_float();
      out->text = in.dump();
      return true;
    case Json::value_t::string:
      out->kind = FsNode::Kind::kText;
      out->quoted = true;
      out->text = in.get<std::string>();
      return true;
    default:
      out->kind = FsNode::Kind::kOther;
      out->text = in.dump();  // true, false, null
      return true;
  }
}

// The token of `text` around byte `at`: what the JSON parser stopped on.
std::string TokenAround(const std::string& text, size_t at) {
  auto part = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' ||
           c == '-';
  };
  at = std::min(at, text.size());
  size_t from = at, to = at;
  while (from > 0 && part(text[from - 1])) --from;
  while (to < text.size() && part(text[to])) ++to;
  return text.substr(from, to - from);
}

bool ParseJson(const std::string& text, const std::string& path, FsNode* root,
               std::string* error) {
  // nlohmann-json keeps the last of two equal keys; a calibration with two camera
  // matrices is refused instead. The parser's callback sees every key in order.
  std::vector<std::set<std::string>> open;
  std::string duplicate;
  struct TooDeep {};  // thrown out of the parser: nlohmann-json nests without a limit
  const Json::parser_callback_t callback = [&](int depth, Json::parse_event_t event,
                                               Json& parsed) {
    const bool starts = event == Json::parse_event_t::object_start ||
                        event == Json::parse_event_t::array_start;
    if (starts && depth >= kMaxNesting) throw TooDeep{};
    if (event == Json::parse_event_t::object_start) {
      open.emplace_back();
    } else if (event == Json::parse_event_t::object_end && !open.empty()) {
      open.pop_back();
    } else if (event == Json::parse_event_t::key && !open.empty() && duplicate.empty() &&
               !open.back().insert(parsed.get<std::string>()).second) {
      duplicate = parsed.get<std::string>();
    }
    return true;
  };
  Json json;
  try {
    json = Json::parse(text, callback);
  } catch (const TooDeep&) {
    *error = path + ": expected " + std::string(kTooDeep) + ", found more";
    return false;
  } catch (const Json::parse_error& e) {
    // e.byte: 1-based offset of the last byte read, where the error is.
    const size_t at = e.byte > 0 ? e.byte - 1 : 0;
    const std::string token = TokenAround(text, at);
    if (IsYamlNonFinite(token)) {
      // cv::FileStorage writes infinity and NaN into JSON as YAML does (.Inf, .Nan),
      // which is not JSON: the value is what is wrong, so name it as such.
      *error = Where(path, LineOf(text, at)) + ": expected a finite number, found " +
               Quote(token);
      return false;
    }
    std::string what = e.what();
    const size_t detail = what.find(": ", what.find("column"));
    // nlohmann-json's own words from "syntax error while parsing ..." on.
    *error = Where(path, LineOf(text, at)) +
             ": expected JSON (the file starts with '{'), found " +
             OneLine(detail == std::string::npos ? what : what.substr(detail + 2));
    return false;
  } catch (const Json::exception& e) {
    // Number overflow (1e999) is nlohmann-json's only error of this kind on parsing.
    std::string what = e.what();
    const size_t detail = what.find("] ");
    *error = path + ": expected JSON numbers within the range of a double, found " +
             OneLine(detail == std::string::npos ? what : what.substr(detail + 2));
    return false;
  }
  if (!duplicate.empty()) {
    *error = path + ": expected each key once in an object, found " + Quote(duplicate) +
             " twice";
    return false;
  }
  int budget = kMaxNodes;
  if (!FromJson(json, true, &budget, root)) {
    *error = path + ": expected at most " + std::to_string(kMaxNodes) +
             " values under the four keys, found more";
    return false;
  }
  return true;
}

// --- The calibration --------------------------------------------------------------

struct Matrix {
  int rows = 0, cols = 0;
  std::vector<double> data;  // row-major
  std::vector<int> lines;    // of each datum
  int line = 0;
};

class Checker {
 public:
  Checker(const std::string& path, std::string* error) : path_(path), error_(error) {}

  bool Fail(int line, const std::string& label, const std::string& expected,
            const std::string& found) {
    *error_ = Where(path_, line) + ": " + (label.empty() ? "" : label + ": ") +
              "expected " + expected + ", found " + found;
    return false;
  }

  // The value of `key` in the map `node` (nullptr when absent).
  static const FsNode* Member(const FsNode& node, const std::string& key) {
    for (size_t i = 0; i < node.keys.size(); ++i)
      if (node.keys[i] == key) return &node.values[i];
    return nullptr;
  }

  bool Required(const FsNode& map, const std::string& key, const std::string& label,
                const FsNode** value) {
    *value = Member(map, key);
    if (*value != nullptr) return true;
    return Fail(label.empty() ? 0 : map.line, label, "key " + key, "no such key");
  }

  bool PositiveInt(const FsNode& node, const std::string& label, int* value) {
    if (node.kind != FsNode::Kind::kNumber || !node.integer || !(node.number >= 1.0) ||
        node.number > INT_MAX)
      return Fail(node.line, label, "a positive integer", Describe(node));
    *value = static_cast<int>(node.number);
    return true;
  }

  bool ReadMatrix(const FsNode& node, const std::string& key, Matrix* m) {
    m->line = node.line;
    if (node.kind != FsNode::Kind::kMap)
      return Fail(node.line, key, "an opencv-matrix (rows, cols, dt, data)",
                  Describe(node));
    if (!node.tag.empty() && node.tag != kYamlMatrixTag)
      return Fail(node.line, key, "the tag !!opencv-matrix", ShownTag(node.tag));
    for (const std::string& k : node.keys) {
      if (k != "rows" && k != "cols" && k != "dt" && k != "data" && k != "type_id")
        return Fail(node.line, key, "only rows, cols, dt and data in an opencv-matrix",
                    "key " + Quote(k));
    }
    if (const FsNode* type = Member(node, "type_id");
        type != nullptr &&
        !(type->kind == FsNode::Kind::kText && type->text == "opencv-matrix"))
      return Fail(type->line, key + ": type_id", "opencv-matrix", Describe(*type));
    const FsNode *rows, *cols, *dt, *data;
    if (!Required(node, "rows", key, &rows) ||
        !PositiveInt(*rows, key + ": rows", &m->rows) ||
        !Required(node, "cols", key, &cols) ||
        !PositiveInt(*cols, key + ": cols", &m->cols) ||
        !Required(node, "dt", key, &dt) || !Required(node, "data", key, &data))
      return false;
    // One channel of any numeric type: the numbers are read as they are written.
    static const std::set<std::string> kTypes = {"d", "f", "i", "s", "w", "u", "c"};
    if (dt->kind != FsNode::Kind::kText || kTypes.count(dt->text) == 0)
      return Fail(dt->line, key + ": dt", "d or f (one channel; also u, c, w, s, i)",
                  Describe(*dt));
    if (data->kind != FsNode::Kind::kSequence)
      return Fail(data->line, key + ": data", "a list of numbers", Describe(*data));
    const size_t n = static_cast<size_t>(m->rows) * static_cast<size_t>(m->cols);
    if (data->values.size() != n)
      return Fail(data->line, key + ": data",
                  "rows x cols = " + std::to_string(m->rows) + " x " +
                      std::to_string(m->cols) + " = " + std::to_string(n) + " numbers",
                  std::to_string(data->values.size()));
    for (size_t i = 0; i < n; ++i) {
      const FsNode& item = data->values[i];
      const std::string label = key + ": data[" + std::to_string(i) + "]";
      if (item.kind != FsNode::Kind::kNumber)
        return Fail(item.line, label, "a number", Describe(item));
      if (!std::isfinite(item.number))
        return Fail(item.line, label, "a finite number", Quote(item.text));
      m->data.push_back(item.number);
      m->lines.push_back(item.line > 0 ? item.line : data->line);
    }
    return true;
  }

  bool CameraMatrix(const Matrix& k, OpenCvCamera* camera) {
    const std::string key = "camera_matrix";
    if (k.rows != 3 || k.cols != 3) return Fail(k.line, key, "a 3x3 matrix", Shape(k));
    auto at = [&](int r, int c) { return k.data[3 * r + c]; };
    const double fx = at(0, 0), fy = at(1, 1);
    const char* names[] = {"K[1][0]", "K[2][0]", "K[2][1]", "K[2][2]"};
    const int index[] = {3, 6, 7, 8};
    for (int i = 0; i < 4; ++i) {
      const double want = i == 3 ? 1.0 : 0.0;
      if (k.data[index[i]] != want)
        return Fail(k.lines[index[i]], key, "a pinhole matrix [fx 0 cx; 0 fy cy; 0 0 1]",
                    std::string(names[i]) + " = " + FormatNumber(k.data[index[i]]));
    }
    if (!(fx > 0.0) || !(fy > 0.0))
      return Fail(k.line, key, "fx > 0 and fy > 0",
                  "fx = " + FormatNumber(fx) + ", fy = " + FormatNumber(fy));
    if (std::fabs(fx - fy) > kOpenCvSquarePixelTolerance * std::max(fx, fy))
      return Fail(k.line, key,
                  "fx = fy within 1e-6 relative (square pixels: a camera has one pixel "
                  "pitch)",
                  "fx = " + FormatNumber(fx) + ", fy = " + FormatNumber(fy));
    if (std::fabs(at(0, 1)) > kOpenCvSquarePixelTolerance * fx)
      return Fail(k.lines[1], key, "no skew (K[0][1] = 0 within 1e-6 fx)",
                  "K[0][1] = " + FormatNumber(at(0, 1)));
    // Exact when fx == fy, as OpenCV's own square-pixel calibrations write them.
    camera->f_px = fx == fy ? fx : 0.5 * (fx + fy);
    camera->cx_px = at(0, 2);
    camera->cy_px = at(1, 2);
    return true;
  }

  bool Distortion(const Matrix& d, OpenCvCamera* camera) {
    const std::string key = "distortion_coefficients";
    if (d.rows != 1 && d.cols != 1)
      return Fail(d.line, key, "a 1xN or Nx1 matrix", Shape(d));
    const size_t n = d.data.size();
    if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
      return Fail(
          d.line, key,
          "4, 5, 8, 12 or 14 coefficients (k1 k2 p1 p2 [k3 [k4 k5 k6 [s1 s2 s3 s4 "
          "[tauX tauY]]]])",
          std::to_string(n));
    // OpenCV's longer vectors add terms we do not model; written as zeros (a 5-term
    // model stored in a 14-vector) they change nothing and are accepted.
    static const char* const kExtra[] = {"k4", "k5", "k6",   "s1",  "s2",
                                         "s3", "s4", "tauX", "tauY"};
    for (size_t i = 5; i < n; ++i) {
      if (d.data[i] != 0.0)
        return Fail(d.lines[i], key,
                    "every term after k3 = 0 (boresight models k1 k2 p1 p2 k3 only: not "
                    "OpenCV's rational k4 k5 k6, thin-prism s1 s2 s3 s4 or tilt tauX "
                    "tauY terms)",
                    std::string(kExtra[i - 5]) + " = " + FormatNumber(d.data[i]));
    }
    BrownConrady& b = camera->distortion;
    b.k1 = d.data[0];
    b.k2 = d.data[1];
    b.p1 = d.data[2];
    b.p2 = d.data[3];
    b.k3 = n > 4 ? d.data[4] : 0.0;
    return true;
  }

  bool Calibration(const FsNode& root, OpenCvCamera* camera) {
    if (root.kind != FsNode::Kind::kMap)
      return Fail(root.line, "",
                  "an OpenCV FileStorage file (a YAML or JSON map of image_width, "
                  "image_height, camera_matrix, distortion_coefficients)",
                  root.kind == FsNode::Kind::kOther ? "nothing" : Describe(root));
    const FsNode *width, *height, *k, *d;
    Matrix km, dm;
    return Required(root, "image_width", "", &width) &&
           PositiveInt(*width, "image_width", &camera->image_width) &&
           Required(root, "image_height", "", &height) &&
           PositiveInt(*height, "image_height", &camera->image_height) &&
           Required(root, "camera_matrix", "", &k) &&
           ReadMatrix(*k, "camera_matrix", &km) && CameraMatrix(km, camera) &&
           Required(root, "distortion_coefficients", "", &d) &&
           ReadMatrix(*d, "distortion_coefficients", &dm) && Distortion(dm, camera);
  }

 private:
  static std::string Shape(const Matrix& m) {
    return std::to_string(m.rows) + "x" + std::to_string(m.cols);
  }

  const std::string& path_;
  std::string* error_;
};

// First control byte other than tab, CR and LF (NUL included): a binary file.
bool CheckNotBinary(const std::string& text, const std::string& path,
                    std::string* error) {
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "0x%02X", c);
      *error = Where(path, LineOf(text, i)) +
               ": expected a text file (OpenCV FileStorage YAML or JSON), found byte " +
               hex;
      return false;
    }
  }
  return true;
}

std::string Sci(double value) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.16e", value);
  return buf;
}

// "a, b, c" with a line break and `indent` after every `per_line` numbers.
std::string NumberList(const std::vector<double>& values, size_t per_line,
                       const std::string& indent) {
  std::string out;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += i % per_line == 0 ? ",\n" + indent : ", ";
    out += Sci(values[i]);
  }
  return out;
}

double FocalPx(double focal_m, double pixel_m) {
  // focal_m / pixel_m need not give back the fx of focal_m = fx * pixel_m (about one
  // value in ten is off by an ulp). Of the doubles next to the quotient, those that map
  // back to focal_m are equally good (camera.csv cannot tell them apart); the shortest
  // decimal of them is taken, so that an fx like 2000.5 comes back as it was and an
  // import of the export gives focal_m to the bit. None maps back (focal_m not itself a
  // product): the quotient.
  const double quotient = focal_m / pixel_m;
  double best = quotient;
  size_t best_digits = SIZE_MAX;
  double below = quotient, above = quotient;
  for (int step = 0; step <= 4; ++step) {
    for (const double f : {below, above}) {
      const size_t digits = FormatNumber(f).size();
      if (f * pixel_m == focal_m && digits < best_digits) {
        best = f;
        best_digits = digits;
      }
    }
    below = std::nextafter(below, -HUGE_VAL);
    above = std::nextafter(above, HUGE_VAL);
  }
  return best;
}

}  // namespace

bool ParseOpenCvCamera(const std::string& text, const std::string& path,
                       OpenCvCamera* camera, std::string* error) {
  *camera = OpenCvCamera{};
  // A byte-order mark is not content; blanked rather than cut, so offsets stay.
  std::string body = text;
  if (body.rfind("\xEF\xBB\xBF", 0) == 0) body.replace(0, 3, "   ");
  if (!CheckNotBinary(body, path, error)) return false;
  const size_t first = body.find_first_not_of(" \t\r\n");
  const char lead = first == std::string::npos ? '\0' : body[first];
  if (lead == '<') {
    *error = Where(path, LineOf(body, first)) +
             ": expected an OpenCV FileStorage file in YAML or JSON, found XML (not read "
             "here: cv::FileStorage converts it, writing a .yaml or .json)";
    return false;
  }
  FsNode root;
  if (lead == '{' ? !ParseJson(body, path, &root, error)
                  : !ParseYaml(body, path, &root, error))
    return false;
  return Checker(path, error).Calibration(root, camera);
}

bool ReadOpenCvCamera(const std::string& path, OpenCvCamera* camera, std::string* error) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  // Only a regular file: opening a FIFO would wait for a writer.
  if (ec || status.type() != fs::file_type::regular) {
    const char* found = ec || status.type() == fs::file_type::not_found ? "nothing"
                        : status.type() == fs::file_type::directory     ? "a directory"
                                                                    : "a special file";
    *error = path + ": expected an OpenCV calibration file, found " + found;
    return false;
  }
  constexpr uintmax_t kMaxBytes = 16u << 20;  // a calibration is a few kB
  const uintmax_t size = fs::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) {
    *error = path + ": expected an OpenCV calibration file, found nothing readable";
    return false;
  }
  if (size > kMaxBytes) {
    *error = path + ": expected an OpenCV calibration file of at most 16 MiB, found " +
             std::to_string(size) + " bytes";
    return false;
  }
  std::string text(static_cast<size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  return ParseOpenCvCamera(text, path, camera, error);
}

std::string OpenCvCameraText(const OpenCvCamera& camera, OpenCvFormat format) {
  const std::vector<double> k = {camera.f_px,  0.0, camera.cx_px, 0.0, camera.f_px,
                                 camera.cy_px, 0.0, 0.0,          1.0};
  const BrownConrady& b = camera.distortion;
  const std::vector<double> d = {b.k1, b.k2, b.p1, b.p2, b.k3};  // OpenCV's order
  const std::string w = std::to_string(camera.image_width);
  const std::string h = std::to_string(camera.image_height);
  // The layout of cv::FileStorage's own output (indents, `data: [ ... ]`), three numbers
  // a line: K one row a line.
  const bool yaml = format == OpenCvFormat::kYaml;
  auto matrix = [yaml](const std::string& name, int rows, int cols,
                       const std::vector<double>& data) {
    const std::string numbers = NumberList(data, 3, yaml ? "       " : "            ");
    if (yaml)
      return name + ": !!opencv-matrix\n   rows: " + std::to_string(rows) +
             "\n   cols: " + std::to_string(cols) + "\n   dt: d\n   data: [ " + numbers +
             " ]\n";
    return "    \"" + name + "\": {\n        \"type_id\": \"opencv-matrix\",\n" +
           "        \"rows\": " + std::to_string(rows) +
           ",\n        \"cols\": " + std::to_string(cols) +
           ",\n        \"dt\": \"d\",\n        \"data\": [ " + numbers + " ]\n    }";
  };
  if (yaml)
    return "%YAML:1.0\n---\nimage_width: " + w + "\nimage_height: " + h + "\n" +
           matrix("camera_matrix", 3, 3, k) + matrix("distortion_coefficients", 1, 5, d);
  return "{\n    \"image_width\": " + w + ",\n    \"image_height\": " + h + ",\n" +
         matrix("camera_matrix", 3, 3, k) + ",\n" +
         matrix("distortion_coefficients", 1, 5, d) + "\n}\n";
}

Camera CameraFromOpenCv(const OpenCvCamera& opencv, double pixel_m) {
  Camera camera;
  camera.focal_m = opencv.f_px * pixel_m;
  camera.pixel_m = pixel_m;
  camera.cols = opencv.image_width;
  camera.rows = opencv.image_height;
  // Same pixel grid (column right, row down, (0, 0) the centre of the top-left pixel)
  // and same normalised x, y: docs/camera-import.md.
  camera.cx_px = opencv.cx_px;
  camera.cy_px = opencv.cy_px;
  camera.distortion = opencv.distortion;
  return camera;
}

OpenCvCamera OpenCvFromCamera(const Camera& camera, double focal_m,
                              const InteriorOrientation& interior) {
  OpenCvCamera opencv;
  opencv.image_width = camera.cols;
  opencv.image_height = camera.rows;
  opencv.f_px = FocalPx(focal_m, camera.pixel_m);
  opencv.cx_px = interior.cx_px;
  opencv.cy_px = interior.cy_px;
  opencv.distortion = interior.distortion;
  return opencv;
}

}  // namespace boresight::io
