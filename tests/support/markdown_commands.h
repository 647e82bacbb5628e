// Test helper: what a Markdown page shows a reader, for the docs test (tests/docs_test.cc): its
// heading anchors, its relative links and the tool command lines of its ```sh blocks.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace valvemap::testing {

// A link target as written, `[text](target)` or `![alt](target)`, outside code.
struct MarkdownLink {
  int line = 0;
  std::string target;
};

// One command of a ```sh block, split into words as the shell would (quotes removed).
struct ShellCommand {
  int line = 0;                    // the line it starts on (1-based, in the page)
  std::vector<std::string> words;  // words[0] the program
};

// GitHub's anchors of the page's headings ("## Valve maps: `fit`" -> "valve-maps-fit"; a repeated
// heading gets -1, -2, ...). Headings inside fenced blocks do not count.
std::set<std::string> HeadingAnchors(const std::string& markdown);

// Every inline link and image outside fenced blocks and code spans; the text may wrap lines.
std::vector<MarkdownLink> Links(const std::string& markdown);

// The commands of every ```sh (or ```bash, ```shell) block, one per simple command:
//  - a line ending in a backslash continues on the next, and so does an unclosed quote;
//  - a word starting with an unquoted # starts a comment, to the end of the line;
//  - ; && || | & separate commands; redirections (> >> < 2> 2>&1 and their targets) are
//    dropped; here-document bodies (<<WORD ... WORD) are data, not commands;
//  - leading VAR=value assignments and the prefixes env, time, /usr/bin/time, do, then, else,
//    !, ( and { are dropped, so words[0] is the program that runs;
//  - a <placeholder> (letters, digits, _ and -; e.g. -I<prefix>/include) stands for a value the
//    reader fills in and is replaced by its name ("prefix/include"): the shell would read it as
//    a redirection, which no page means.
// Blocks of other languages (```toml, ```yaml, plain ``` transcripts) are not commands.
std::vector<ShellCommand> ShellCommands(const std::string& markdown);

}  // namespace valvemap::testing
