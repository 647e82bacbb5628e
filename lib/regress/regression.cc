#include "regress/regression.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <numeric>
#include <ostream>
#include <utility>

#include "base/number_text.h"
#include "base/parallel_chunks.h"

namespace valvemap::regress {
namespace {

namespace fs = std::filesystem;

// A directory made for one run and removed with everything in it when the run ends.
class TemporaryDirectory {
 public:
  static Expected<TemporaryDirectory> Create() {
    std::string pattern = (fs::temp_directory_path() / "valvemap-regress-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      return BadInput("cannot create a temporary directory " + pattern + ": " + std::strerror(errno));
    }
    return TemporaryDirectory(pattern);
  }
  TemporaryDirectory(TemporaryDirectory&& other) noexcept : path_(std::exchange(other.path_, {})) {}
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(TemporaryDirectory&&) = delete;
  ~TemporaryDirectory() {
    std::error_code ignored;
    if (!path_.empty()) fs::remove_all(path_, ignored);
  }
  const std::string& path() const { return path_; }

 private:
  explicit TemporaryDirectory(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

}  // namespace

Expected<void> RegressionOptions::Validate(const Manifest& manifest) const {
  if (jobs < 1) return UsageError("--jobs: expected at least 1, got " + std::to_string(jobs));
  std::error_code error;
  if (tools_dir.empty() || !fs::is_directory(tools_dir, error)) {
    return UsageError("--tools: expected the directory of valvemap, sysid and valvesim, got \"" + tools_dir + "\"");
  }
  for (const std::string& name : cases) {
    if (std::none_of(manifest.cases.begin(), manifest.cases.end(), [&](const Case& c) { return c.name == name; })) {
      std::string names;
      for (const Case& c : manifest.cases) names += (names.empty() ? "" : ", ") + c.name;
      return UsageError("--case: no case \"" + name + "\" in " + manifest.path + " (cases: " + names + ")");
    }
  }
  return {};
}

int RegressionResult::failed() const {
  return static_cast<int>(std::count_if(results.begin(), results.end(), [](const CaseResult& r) { return !r.pass(); }));
}

std::vector<const Case*> SelectCases(const Manifest& manifest, const RegressionOptions& options) {
  std::vector<const Case*> selected;
  for (const Case& c : manifest.cases) {
    const bool chosen =
        options.cases.empty() || std::find(options.cases.begin(), options.cases.end(), c.name) != options.cases.end();
    if (chosen && InShard(c.name, options.shard)) selected.push_back(&c);
  }
  return selected;
}

Expected<RegressionResult> RunRegression(const Manifest& manifest, const RegressionOptions& options,
                                         std::ostream& progress) {
  if (Expected<void> valid = options.Validate(manifest); !valid) return std::unexpected(valid.error());
  const auto start = std::chrono::steady_clock::now();
  RegressionResult run;
  run.cases = SelectCases(manifest, options);
  run.results.resize(run.cases.size());

  std::optional<TemporaryDirectory> temporary;
  std::string work_root = options.work_dir;
  if (work_root.empty()) {
    Expected<TemporaryDirectory> made = TemporaryDirectory::Create();
    if (!made) return std::unexpected(made.error());
    temporary.emplace(std::move(*made));
    work_root = temporary->path();
  }
  CaseEnvironment base;
  base.tools_dir = fs::absolute(options.tools_dir).lexically_normal().string();
  base.data_dir =
      fs::absolute(options.data_dir.empty() ? manifest.directory : options.data_dir).lexically_normal().string();
  base.manifest_dir = manifest.directory;
  if (std::getenv("SOURCE_DATE_EPOCH") == nullptr)
    base.environment.emplace_back("SOURCE_DATE_EPOCH", kDefaultSourceDateEpoch);

  // Launch order: most steps first (longest-processing-time-first on the number of tool runs),
  // so the longest case does not start last and leave a core idle; ties in manifest order.
  std::vector<std::size_t> order(run.cases.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return run.cases[a]->steps.size() > run.cases[b]->steps.size();
  });
  std::mutex progress_mutex;
  std::size_t finished = 0;
  RunChunks(run.cases.size(), static_cast<unsigned>(options.jobs), [&](std::size_t k) {
    const std::size_t i = order[k];
    CaseEnvironment environment = base;
    environment.work_dir = (fs::absolute(work_root) / run.cases[i]->name).string();
    run.results[i] = RunCase(*run.cases[i], environment);
    const CaseResult& r = run.results[i];
    const std::lock_guard lock(progress_mutex);
    progress << "[" << ++finished << "/" << run.cases.size() << "] " << r.name << (r.pass() ? " pass " : " FAIL ")
             << Printf("%.1f s", r.seconds) << (r.pass() ? "" : ": " + r.message) << "\n"
             << std::flush;
  });
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace valvemap::regress
