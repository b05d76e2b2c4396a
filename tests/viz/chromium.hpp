#pragma once
// Headless Chromium for the viewer's end-to-end tests (docs/viewer.md, Headless Chromium): run a
// page from disk with no network, read the status element the page writes.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace tensegrone::viz::test {

namespace fs = std::filesystem;
using Json = nlohmann::json;

inline const char* const kChromium = "/usr/bin/chromium";

inline fs::path artifactDir() {
  const fs::path dir = fs::path(TENSEGRONE_CLI).parent_path().parent_path() / "viz-artifacts";
  fs::create_directories(dir);
  return dir;
}

/// Runs Chromium headless on a file:// URL with the flags of docs/viewer.md (Headless Chromium); no
/// network (every host unresolvable, a dead proxy). `virtual_ms` 0: no virtual time (the page's
/// clock is the real one; the DOM is dumped once the page has loaded). Returns the exit status.
inline int chromium(const std::string& url, const std::string& mode, const fs::path& out,
                    const std::string& profile, const std::string& size = "1280,800",
                    int virtual_ms = 2000) {
  fs::remove_all(profile);
  const std::string cmd =
      std::string("timeout 120 ") + kChromium +
      " --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --disable-quic "
      "--no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --host-resolver-rules='MAP * ~NOTFOUND' --proxy-server=127.0.0.1:9"
      " --window-size=" +
      size + " --hide-scrollbars" +
      (virtual_ms > 0 ? " --virtual-time-budget=" + std::to_string(virtual_ms) : std::string()) +
      " --user-data-dir=" + profile + " " + mode + " '" + url + "' > '" + out.string() +
      ".stdout' 2> '" + out.string() + ".stderr'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The page's own report: the JSON inside <pre id="tg-status">, from the dumped DOM.
inline Json statusOf(const std::string& dom) {
  const std::string open = "<pre id=\"tg-status\"";
  const auto a = dom.find(open);
  if (a == std::string::npos) return Json();
  const auto b = dom.find('>', a) + 1;
  std::string text = dom.substr(b, dom.find("</pre>", b) - b);
  for (auto [from, to] : {std::pair<std::string, std::string>{"&quot;", "\""},
                          {"&lt;", "<"},
                          {"&gt;", ">"},
                          {"&amp;", "&"}}) {
    for (auto p = text.find(from); p != std::string::npos; p = text.find(from, p + to.size()))
      text.replace(p, from.size(), to);
  }
  return Json::parse(text, nullptr, false);
}

}  // namespace tensegrone::viz::test
