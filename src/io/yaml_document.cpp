#include "io/yaml_document.h"

#include <algorithm>
#include <cctype>
#include <mutex>
#include <sstream>
#include <string_view>

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include "io/input_error.h"

namespace stokeslux {

namespace {

// Remembers where each document starts; nothing else of the events is needed.
struct DocumentStarts : YAML::EventHandler {
  YAML::Mark last;
  void OnDocumentStart(const YAML::Mark& mark) override { last = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Throws InputError unless the text is one YAML document (a pass of the parser over its
// events, before the nodes are built).
void check_one_document(const std::string& text, const std::string& name) {
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    const std::size_t line_start = text.rfind('\n', nul);
    const std::size_t column = line_start == std::string::npos ? nul + 1 : nul - line_start;
    throw InputError(fmt::format("{}:{}:{}: a NUL byte: this is a binary file, not YAML text", name,
                                 std::count(text.begin(), text.begin() + nul, '\n') + 1, column));
  }
  // Two documents at most are parsed, so a token the parser never consumes cannot loop.
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  parser.HandleNextDocument(starts);
  if (parser.HandleNextDocument(starts)) {
    const YAML::Mark& m = starts.last;
    const std::string_view rest = std::string_view(text).substr(
        m.pos >= 0 && static_cast<std::size_t>(m.pos) < text.size() ? m.pos : text.size());
    std::string_view before = std::string_view(text).substr(0, text.size() - rest.size());
    while (!before.empty() && std::isspace(static_cast<unsigned char>(before.back())))
      before.remove_suffix(1);
    const bool ended = before.size() >= 3 && before.substr(before.size() - 3) == "...";
    if (rest.substr(0, 3) == "---" || rest.empty() || ended)
      throw InputError(
          fmt::format("{}:{}:{}: a scene file holds one YAML document, and a "
                      "second starts here ('---' separates documents)",
                      name, m.line + 1, m.column + 1));
    throw InputError(fmt::format("{}:{}:{}: YAML syntax error: '{}' cannot stand here", name,
                                 m.line + 1, m.column + 1, rest.substr(0, 1)));
  }
}

}  // namespace

YAML::Node load_one_document(const std::string& text, const std::string& name) {
  // The last small text that passed the check is remembered: a sweep reads the same file
  // once per value, and the check is half of the time parsing takes. (The nodes are built
  // anew each time: a copy of yaml-cpp nodes loses their lines and columns.)
  constexpr std::size_t kKeptBytes = 1 << 20;
  static std::mutex lock;
  static std::string checked_text, checked_name;
  try {
    bool checked = false;
    {
      const std::lock_guard<std::mutex> hold(lock);
      checked = !checked_text.empty() && text == checked_text && name == checked_name;
    }
    if (!checked) {
      check_one_document(text, name);
      if (text.size() <= kKeptBytes) {
        const std::lock_guard<std::mutex> hold(lock);
        checked_text = text;
        checked_name = name;
      }
    }
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(fmt::format("{}:{}:{}: YAML nesting deeper than {} levels (the limit)", name,
                                 e.mark.line + 1, e.mark.column + 1, e.depth() - 1));
  } catch (const YAML::ParserException& e) {
    throw InputError(fmt::format("{}:{}:{}: YAML syntax error: {}", name, e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
}

}  // namespace stokeslux
