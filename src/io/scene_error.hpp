#pragma once
// Everything wrong with a scene, each as `where: key: what was expected`, where `where` is
// file:line:column (or the --set argument that supplied the value); a file that cannot be
// opened is `path: cannot open: reason`.
#include <stdexcept>
#include <string>
#include <vector>

namespace bsph {

struct SceneIssue {
  std::string where;
  std::string key;
  std::string message;
  std::string str() const { return where + ": " + (key.empty() ? "" : key + ": ") + message; }  // no key: the file itself
};

class SceneError : public std::runtime_error {
 public:
  explicit SceneError(std::vector<SceneIssue> issues)
      : std::runtime_error(join(issues)), issues_(std::move(issues)) {}
  const std::vector<SceneIssue>& issues() const { return issues_; }

 private:
  static std::string join(const std::vector<SceneIssue>& issues) {
    std::string s;
    for (const auto& i : issues) s += i.str() + "\n";
    return s;
  }
  std::vector<SceneIssue> issues_;
};

}  // namespace bsph
