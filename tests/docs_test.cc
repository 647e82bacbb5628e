// README.md, CONTRIBUTING.md and docs/*.md show what runs: every relative link resolves to a file of the
// checkout (and to a heading of it when it names an anchor), and every command line of a ```sh
// block that runs one of the tools is accepted by that tool's parser (`TOOL --parse-only ARGS`,
// apps/common/cli.h: the flags, values and required arguments, without running the command).
// Which lines are commands, and how continuations, comments and <placeholders> are read, is
// said in tests/support/markdown_commands.h; lines that run another program (cc, cmake,
// scripts/..., printf) are not checked. VALVEMAP_DOCS_ROOT checks another checkout's pages
// (a scratch copy) with the tools of this build.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "markdown_commands.h"
#include "regress/child_process.h"

namespace valvemap::testing {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTools = {"valvemap", "sysid", "valvesim"};
constexpr double kParseTimeoutS = 60.0;  // a parse takes ~0.1 s; a hang is a failure, not a stall

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path DocsRoot() {
  const char* root = std::getenv("VALVEMAP_DOCS_ROOT");
  return fs::canonical(root != nullptr && *root != '\0' ? root : VALVEMAP_SOURCE_DIR);
}

// README.md, CONTRIBUTING.md and docs/*.md, relative to the root.
std::vector<fs::path> Pages(const fs::path& root) {
  std::vector<fs::path> pages = {"README.md", "CONTRIBUTING.md"};
  std::vector<fs::path> docs;
  for (const fs::directory_entry& entry : fs::directory_iterator(root / "docs")) {
    if (entry.path().extension() == ".md") docs.push_back(fs::relative(entry.path(), root));
  }
  std::sort(docs.begin(), docs.end());
  pages.insert(pages.end(), docs.begin(), docs.end());
  return pages;
}

bool IsInside(const fs::path& path, const fs::path& root) {
  const std::string text = path.string();
  return text == root.string() || text.rfind(root.string() + "/", 0) == 0;
}

// "page:line: link "target": what is wrong", one per broken link of `page`.
std::vector<std::string> BrokenLinks(const fs::path& root, const fs::path& page) {
  static const std::regex kScheme(R"(^[A-Za-z][A-Za-z0-9+.-]*:.*)");
  std::vector<std::string> broken;
  for (const MarkdownLink& link : Links(ReadText(root / page))) {
    if (std::regex_match(link.target, kScheme)) continue;  // a web address: not a file of the checkout
    const std::size_t hash = link.target.find('#');
    const std::string file = link.target.substr(0, hash);
    const std::string anchor = hash == std::string::npos ? "" : link.target.substr(hash + 1);
    const fs::path target = file.empty() ? root / page : fs::weakly_canonical(root / page.parent_path() / file);
    const std::string where = page.string() + ":" + std::to_string(link.line) + ": link \"" + link.target + "\": ";
    if (!IsInside(target, root)) {
      broken.push_back(where + "outside the repository");
    } else if (!fs::exists(target)) {
      broken.push_back(where + "no such file");
    } else if (!anchor.empty() && !HeadingAnchors(ReadText(target)).count(anchor)) {
      broken.push_back(where + "no heading with anchor \"" + anchor + "\" in " + fs::relative(target, root).string());
    }
  }
  return broken;
}

// The commands of `page` that run one of the tools: by name, or by a path to it
// (build/apps/valvemap).
std::vector<ShellCommand> ToolCommands(const fs::path& page_file) {
  std::vector<ShellCommand> tool_commands;
  for (ShellCommand& command : ShellCommands(ReadText(page_file))) {
    const std::string program = fs::path(command.words[0]).filename();
    if (std::find(kTools.begin(), kTools.end(), program) != kTools.end()) {
      command.words[0] = program;
      tool_commands.push_back(std::move(command));
    }
  }
  return tool_commands;
}

std::string Joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : " ") + word;
  return text;
}

// Runs `TOOL --parse-only ARGS` from the root; "" when the parser accepts, else
// "page:line: COMMAND: exit code 2: <stderr>".
std::string ParseFailure(const fs::path& root, const fs::path& page, const ShellCommand& command) {
  const fs::path scratch = fs::temp_directory_path() / ("valvemap_docs_test_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  std::vector<std::string> argv = {std::string(VALVEMAP_TOOLS_DIR) + "/" + command.words[0], "--parse-only"};
  argv.insert(argv.end(), command.words.begin() + 1, command.words.end());
  const Expected<regress::ChildExit> exit = regress::RunChildProcess(argv, root.string(), (scratch / "stdout").string(),
                                                                     (scratch / "stderr").string(), {}, kParseTimeoutS);
  const std::string where = page.string() + ":" + std::to_string(command.line) + ": " + Joined(command.words) + ": ";
  if (!exit) return where + exit.error().message;
  if (exit->ok()) return "";
  std::string stderr_text = ReadText(scratch / "stderr");
  while (!stderr_text.empty() && stderr_text.back() == '\n') stderr_text.pop_back();
  return where + exit->Describe() + ": " + stderr_text;
}

std::vector<std::string> ParseFailures(const fs::path& root, const fs::path& page, int* checked = nullptr) {
  std::vector<std::string> failures;
  for (const ShellCommand& command : ToolCommands(root / page)) {
    if (checked != nullptr) ++*checked;
    if (std::string failure = ParseFailure(root, page, command); !failure.empty()) failures.push_back(failure);
  }
  return failures;
}

std::string Listed(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// A page written for a test, in a fresh directory that stands for a checkout's root.
class ScratchCheckout : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("valvemap_docs_scratch_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "docs");
    root_ = fs::canonical(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  void Write(const fs::path& relative, const std::string& text) {
    std::ofstream(root_ / relative, std::ios::binary) << text;
  }
  fs::path root_;
};

TEST(MarkdownCommandsTest, ReadsBlocksAsTheShellWould) {
  const std::string page =
      "Prose with `valvemap fit` is not a command.\n"
      "```sh\n"
      "# a comment line\n"
      "valvemap fit runs/*.csv -o model.json   # the table on stdout\n"
      "valvemap export model.json --prefix valve \\\n"
      "    -o valve_params.h\n"
      "SOURCE_DATE_EPOCH=0 sysid fit a.csv --input u --output \"p [bar]\" > fit.txt 2>&1 | head -3\n"
      "cat > rig.json <<'EOF'\n"
      "valvemap info not-a-command.csv\n"
      "EOF\n"
      "cc -I<prefix>/include my.c && build/apps/valvesim rig\n"
      "```\n"
      "```\n"
      "valvemap transcript --not-checked\n"
      "```\n";
  const std::vector<ShellCommand> commands = ShellCommands(page);
  const std::vector<std::pair<int, std::vector<std::string>>> expected = {
      {4, {"valvemap", "fit", "runs/*.csv", "-o", "model.json"}},
      {5, {"valvemap", "export", "model.json", "--prefix", "valve", "-o", "valve_params.h"}},
      {7, {"sysid", "fit", "a.csv", "--input", "u", "--output", "p [bar]"}},
      {7, {"head", "-3"}},
      {8, {"cat"}},
      {11, {"cc", "-Iprefix/include", "my.c"}},
      {11, {"build/apps/valvesim", "rig"}},
  };
  ASSERT_EQ(commands.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(commands[i].line, expected[i].first) << "command " << i;
    EXPECT_EQ(commands[i].words, expected[i].second) << "command " << i;
  }
}

TEST(MarkdownCommandsTest, HeadingAnchorsAreGitHubs) {
  const std::set<std::string> anchors = HeadingAnchors(
      "# valvemap\n## Valve maps: `valvemap fit`, `predict`, `invert`\n### Parallel and sharded runs\n"
      "## Notes\n## Notes\n```sh\n# not a heading\n```\n");
  EXPECT_EQ(anchors, (std::set<std::string>{"valvemap", "valve-maps-valvemap-fit-predict-invert",
                                            "parallel-and-sharded-runs", "notes", "notes-1"}));
}

TEST(MarkdownCommandsTest, LinksOutsideCodeOnly) {
  const std::vector<MarkdownLink> links = Links(
      "See [the\nzone page](docs/valvemap.md#zone) and ![a figure](docs/figures/zone.png).\n"
      "`[not](a-link.md)`\n```\n[nor](this.md)\n```\n[web](https://example.org)\n");
  ASSERT_EQ(links.size(), 3u);
  EXPECT_EQ(links[0].line, 1);
  EXPECT_EQ(links[0].target, "docs/valvemap.md#zone");
  EXPECT_EQ(links[1].line, 2);
  EXPECT_EQ(links[1].target, "docs/figures/zone.png");
  EXPECT_EQ(links[2].line, 7);
  EXPECT_EQ(links[2].target, "https://example.org");
}

TEST_F(ScratchCheckout, BrokenLinksAreNamed) {
  Write("README.md",
        "[ok](docs/a.md#usage) [gone](docs/b.md) [anchor](docs/a.md#nowhere)\n"
        "[escape](../elsewhere/notes.md) [self](#valvemap)\n# valvemap\n");
  Write("docs/a.md", "## Usage\n");
  EXPECT_EQ(BrokenLinks(root_, "README.md"),
            (std::vector<std::string>{
                "README.md:1: link \"docs/b.md\": no such file",
                "README.md:1: link \"docs/a.md#nowhere\": no heading with anchor \"nowhere\" in docs/a.md",
                "README.md:2: link \"../elsewhere/notes.md\": outside the repository"}));
}

// The check can fail: a misspelt flag (fit has --bootstrap) and a subcommand that does not exist
// are refused by the tools' parsers with exit code 2, a correct line passes.
TEST_F(ScratchCheckout, AMisspeltFlagIsCaught) {
  Write("docs/a.md",
        "```sh\n"
        "valvemap fit runs/*.csv --bootstrap 200 -o model.json\n"
        "valvemap fit runs/*.csv --bootstrapp 200 -o model.json\n"
        "sysid stpe --stage primary run.csv\n"
        "```\n");
  int checked = 0;
  const std::vector<std::string> failures = ParseFailures(root_, "docs/a.md", &checked);
  EXPECT_EQ(checked, 3);
  ASSERT_EQ(failures.size(), 2u) << Listed(failures);
  EXPECT_EQ(failures[0],
            "docs/a.md:3: valvemap fit runs/*.csv --bootstrapp 200 -o model.json: exit code 2: "
            "The following argument was not expected: --bootstrapp\nRun with --help for more information.");
  EXPECT_EQ(failures[1].substr(0, failures[1].find('\n')),
            "docs/a.md:4: sysid stpe --stage primary run.csv: exit code 2: "
            "sysid: unknown subcommand 'stpe'; did you mean 'step'?");
}

// --parse-only runs nothing: a document the command would write is not written, and a
// recording that does not exist is no error (an earlier line of a block may create it).
TEST_F(ScratchCheckout, ParseOnlyRunsNothing) {
  const fs::path model = root_ / "model.json";
  const std::string tool = std::string(VALVEMAP_TOOLS_DIR) + "/valvemap";
  const auto run = [&](std::vector<std::string> argv) {
    const Expected<regress::ChildExit> exit = regress::RunChildProcess(
        argv, root_.string(), (root_ / "stdout").string(), (root_ / "stderr").string(), {}, kParseTimeoutS);
    EXPECT_TRUE(exit.has_value());
    return exit ? exit->exit_code : -1;
  };
  EXPECT_EQ(run({tool, "--parse-only", "fit", "missing.csv", "-o", model.string()}), 0);
  EXPECT_FALSE(fs::exists(model));
  EXPECT_EQ(run({tool, "fit", "missing.csv", "-o", model.string()}), 3);  // run for real: bad input
  EXPECT_EQ(run({tool, "--parse-only", "pipeline", "missing.toml"}), 0);  // ExistingFile switched off
  EXPECT_EQ(run({tool, "pipeline", "missing.toml"}), 2);
}

TEST(DocsTest, EveryRelativeLinkResolvesInsideTheRepository) {
  const fs::path root = DocsRoot();
  std::vector<std::string> broken;
  for (const fs::path& page : Pages(root)) {
    const std::vector<std::string> page_broken = BrokenLinks(root, page);
    broken.insert(broken.end(), page_broken.begin(), page_broken.end());
  }
  EXPECT_TRUE(broken.empty()) << Listed(broken);
}

// The README is the way in: every page under docs/ is linked from it.
TEST(DocsTest, TheReadmeLinksEveryPage) {
  const fs::path root = DocsRoot();
  std::set<std::string> linked;
  for (const MarkdownLink& link : Links(ReadText(root / "README.md"))) {
    linked.insert(link.target.substr(0, link.target.find('#')));
  }
  for (const fs::path& page : Pages(root)) {
    if (page.parent_path() != "docs") continue;
    EXPECT_TRUE(linked.count(page.string())) << page << " is not linked from README.md";
  }
}

TEST(DocsTest, EveryToolCommandParses) {
  const fs::path root = DocsRoot();
  std::vector<std::string> failures;
  int checked = 0;
  for (const fs::path& page : Pages(root)) {
    const std::vector<std::string> page_failures = ParseFailures(root, page, &checked);
    failures.insert(failures.end(), page_failures.begin(), page_failures.end());
  }
  EXPECT_GT(checked, 0);
  EXPECT_TRUE(failures.empty()) << failures.size() << " of " << checked << " command lines do not parse:\n"
                                << Listed(failures);
}

}  // namespace
}  // namespace valvemap::testing
