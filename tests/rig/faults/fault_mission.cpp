// Runs one fault scenario through benchrig and checks what the run folder says about the
// faults: benchrig must exit 0 (every pass criterion met), report.json must list every
// fault as started and as having injected something, and with --recover-max-s each laser
// fault that is timed must show the stream back within that bound. Each --expect PATH OP N
// (OP one of >=, <=, ==) checks one number of report.json: PATH is dot-separated keys from
// the top; a key into a list picks the first element whose "kind" is that key, so
// faults.entries.reboot.scip11_replies is the reboot entry's count. A missing last key reads
// 0 (the report leaves zero counters out), a missing key before it fails. Prints the table.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace {

struct Expectation {
  std::string path, op;
  double limit = 0;
  std::string text;
};

// "a.b.c>=3" -> {a.b.c, >=, 3}; nullopt when it has no operator or no number.
std::optional<Expectation> parse_expectation(const std::string& s) {
  for (const char* op : {">=", "<=", "=="}) {
    const auto at = s.find(op);
    if (at == std::string::npos || at == 0) continue;
    Expectation e{s.substr(0, at), op, 0, s};
    try {
      std::size_t used = 0;
      e.limit = std::stod(s.substr(at + 2), &used);
      if (used != s.size() - at - 2) return std::nullopt;
    } catch (const std::exception&) {
      return std::nullopt;
    }
    return e;
  }
  return std::nullopt;
}

// The number at path, or an error message.
std::optional<double> lookup(const nlohmann::json& root, const std::string& path, std::string& error) {
  const nlohmann::json* node = &root;
  std::size_t from = 0;
  while (true) {
    const auto dot = path.find('.', from);
    const std::string key = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    const bool last = dot == std::string::npos;
    const nlohmann::json* next = nullptr;
    if (node->is_array()) {
      for (const auto& item : *node)
        if (item.is_object() && item.value("kind", "") == key) {
          next = &item;
          break;
        }
    } else if (node->is_object() && node->contains(key)) {
      next = &(*node)[key];
    }
    if (!next) {
      if (last && node->is_object()) return 0.0;  // a counter the report left out: zero
      error = "no '" + key + "' in " + path;
      return std::nullopt;
    }
    if (last) {
      if (next->is_boolean()) return next->get<bool>() ? 1.0 : 0.0;
      if (!next->is_number()) {
        error = path + " is not a number";
        return std::nullopt;
      }
      return next->get<double>();
    }
    node = next;
    from = dot + 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string benchrig, scenario, out;
  double recover_max_s = -1;
  std::vector<Expectation> expectations;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--benchrig") benchrig = v;
    else if (a == "--scenario") scenario = v;
    else if (a == "--out") out = v;
    else if (a == "--recover-max-s") recover_max_s = std::stod(v);
    else if (a == "--expect") {
      const auto e = parse_expectation(v);
      if (!e) {
        std::cerr << "fault_mission: --expect " << v << ": expected PATH>=N, PATH<=N or PATH==N\n";
        return 2;
      }
      expectations.push_back(*e);
    }    else {
      std::cerr << "fault_mission: unknown option " << a << "\n";
      return 2;
    }
  }
  if (benchrig.empty() || scenario.empty() || out.empty()) {
    std::cerr << "usage: fault_mission --benchrig B --scenario S --out DIR [--recover-max-s X] [--expect PATH>=N ...]\n";
    return 2;
  }
  const std::string cmd = "'" + benchrig + "' run '" + scenario + "' --out '" + out + "' --quiet";
  const int status = std::system(cmd.c_str());
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  int failures = 0;
  if (rc != 0) {
    std::cerr << "FAIL: benchrig exited " << rc << " (0: every criterion met)\n";
    ++failures;
  }
  nlohmann::json report;
  try {
    std::ifstream in(out + "/report.json");
    report = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    std::cerr << "FAIL: " << out << "/report.json: " << e.what() << "\n";
    return 1;
  }
  if (!report.contains("faults")) {
    std::cerr << "FAIL: report.json has no faults section\n";
    return 1;
  }
  std::printf("%-8s %-10s %-18s %8s %10s %9s %11s\n", "t_s", "target", "kind", "started", "injected", "recovered",
              "recover_s");
  for (const auto& f : report["faults"]["entries"]) {
    const bool timed = f.contains("recovered");
    std::printf("%-8.2f %-10s %-18s %8s %10llu %9s %11s\n", f["t_s"].get<double>(),
                f["target"].get<std::string>().c_str(), f["kind"].get<std::string>().c_str(),
                f["started"].get<bool>() ? "yes" : "no",
                static_cast<unsigned long long>(f["injected"].get<uint64_t>()),
                timed ? (f["recovered"].get<bool>() ? "yes" : "NO") : "-",
                f.contains("recover_s") ? std::to_string(f["recover_s"].get<double>()).c_str() : "-");
    if (!f["started"].get<bool>()) {
      std::cerr << "FAIL: fault " << f["kind"] << " at " << f["where"] << " never started\n";
      ++failures;
    }
    if (f["injected"].get<uint64_t>() == 0) {
      std::cerr << "FAIL: fault " << f["kind"] << " at " << f["where"] << " injected nothing\n";
      ++failures;
    }
    if (recover_max_s >= 0 && timed) {
      if (!f["recovered"].get<bool>()) {
        std::cerr << "FAIL: after " << f["kind"] << " the laser stream never came back\n";
        ++failures;
      } else if (f["recover_s"].get<double>() > recover_max_s) {
        std::cerr << "FAIL: after " << f["kind"] << " the stream came back in " << f["recover_s"]
                  << " s (bound " << recover_max_s << " s)\n";
        ++failures;
      }
    }
  }
  if (report["faults"].contains("firmware_fault_counters"))
    std::printf("firmware counters: %s\n", report["faults"]["firmware_fault_counters"].dump().c_str());
  for (const auto& e : expectations) {
    std::string error;
    const auto v = lookup(report, e.path, error);
    if (!v) {
      std::cerr << "FAIL: --expect " << e.text << ": " << error << "\n";
      ++failures;
      continue;
    }
    const bool ok = e.op == ">=" ? *v >= e.limit : e.op == "<=" ? *v <= e.limit : *v == e.limit;
    std::printf("expect %-50s %s (is %g)\n", e.text.c_str(), ok ? "ok" : "FAILED", *v);
    if (!ok) ++failures;
  }
  return failures == 0 ? 0 : 1;
}
