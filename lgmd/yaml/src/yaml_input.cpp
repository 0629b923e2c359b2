#include "lgmd/yaml/yaml_input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>

namespace lgmd::yaml_input {

namespace {

std::string at_line(const std::string& source, size_t line) { return source + ":" + std::to_string(line) + ": "; }

// How deep `text` nests, without parsing it: flow brackets ([ {) outside
// quotes and comments, and on each line the block indentation plus the
// "- " and "? " indicators before its content. The first line where either
// exceeds the limit, or 0.
size_t first_line_too_deep(const std::string& text, int max_depth) {
  const size_t kMaxBlockColumns = static_cast<size_t>(max_depth) * 8;
  int flow = 0;
  char quote = 0;
  size_t line = 1;
  bool line_start = true;
  size_t block = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = true;
      block = 0;
      if (quote == '\'' && flow == 0) quote = 0;  // plain block scalars do not span lines here
      continue;
    }
    if (line_start) {
      if (c == ' ' || ((c == '-' || c == '?') && i + 1 < text.size() && (text[i + 1] == ' ' || text[i + 1] == '\n'))) {
        ++block;
        if (block > kMaxBlockColumns) return line;
        continue;
      }
      line_start = false;
    }
    if (quote) {
      if (c == '\\' && quote == '"') ++i;
      else if (c == quote) quote = 0;
      continue;
    }
    if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || (c == '\'' && (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1]))))) {
      quote = c;
    } else if (c == '[' || c == '{') {
      if (++flow > max_depth) return line;
    } else if ((c == ']' || c == '}') && flow > 0) {
      --flow;
    }
  }
  return 0;
}

void check_tree(const YAML::Node& node, const std::string& source, int depth, int max_depth,
                std::vector<std::string>& errors) {
  const auto line_of = [](const YAML::Node& n) {
    return n.Mark().is_null() ? size_t{0} : static_cast<size_t>(n.Mark().line + 1);
  };
  if (depth > max_depth) {
    errors.push_back(at_line(source, line_of(node)) + "nested deeper than " + std::to_string(max_depth) + " levels");
    return;
  }
  if (node.IsMap()) {
    std::vector<std::string> keys;
    for (const auto& kv : node) {
      if (kv.first.IsScalar()) {
        const std::string& k = kv.first.Scalar();
        for (const auto& seen : keys) {
          if (seen == k) {
            errors.push_back(at_line(source, line_of(kv.first)) + "key " + shown(k) +
                             ": given twice in one mapping (YAML would silently keep the first)");
            break;
          }
        }
        keys.push_back(k);
      }
      check_tree(kv.first, source, depth + 1, max_depth, errors);
      check_tree(kv.second, source, depth + 1, max_depth, errors);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) check_tree(item, source, depth + 1, max_depth, errors);
  }
}

}  // namespace

bool read_file(const std::string& path, size_t max_bytes, std::string& text, std::string& error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    error = std::string("cannot open: ") + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    error = S_ISDIR(st.st_mode) ? "is a folder, not a YAML file" : "is not a regular file";
    ::close(fd);
    return false;
  }
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    error = std::to_string(st.st_size) + " bytes, more than the " + std::to_string(max_bytes) + " this file may have";
    ::close(fd);
    return false;
  }
  text.clear();
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = std::string("read error: ") + std::strerror(errno);
      ::close(fd);
      return false;
    }
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
    if (text.size() > max_bytes) {  // grew while being read
      error = "more than the " + std::to_string(max_bytes) + " bytes this file may have";
      ::close(fd);
      return false;
    }
  }
  ::close(fd);
  return true;
}

std::optional<YAML::Node> parse(const std::string& text, const std::string& source, int max_depth,
                                std::vector<std::string>& errors) {
  if (const size_t line = first_line_too_deep(text, max_depth)) {
    errors.push_back(at_line(source, line) + "nested deeper than " + std::to_string(max_depth) +
                     " levels (not a description this program reads)");
    return std::nullopt;
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // Some parser messages end with the offending character: keep only
    // what cannot be a piece of the file.
    std::string msg = e.msg;
    for (char& c : msg)
      if (!std::isalnum(static_cast<unsigned char>(c)) && std::string_view(" ,.'()_-:").find(c) == std::string_view::npos)
        c = '?';
    errors.push_back(at_line(source, e.mark.is_null() ? 0 : static_cast<size_t>(e.mark.line + 1)) +
                     "YAML syntax: " + msg);
    return std::nullopt;
  }
  const size_t before = errors.size();
  check_tree(root, source, 0, max_depth, errors);
  if (errors.size() != before) return std::nullopt;
  return root;
}

std::string shown(std::string_view s) {
  bool plain = !s.empty() && s.size() <= 40;
  for (const char c : s)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '+' || c == '-');
  return plain ? "'" + std::string(s) + "'" : std::string("(a ") + std::to_string(s.size()) + "-character text, not shown)";
}

}  // namespace lgmd::yaml_input
