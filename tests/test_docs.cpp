// The documentation stands alone: every relative link and repository path in README.md,
// CONTRIBUTING.md and docs/ resolves inside the repository (anchors included), and nothing names
// a file outside it.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/keys.hpp"
#include "cli_helpers.hpp"
#include "scene/loader.hpp"

namespace fs = std::filesystem;
using opendraw::testing::read_text;

namespace {

const fs::path kRoot = fs::canonical(OPENDRAW_SOURCE_DIR);

std::vector<fs::path> documents() {
    std::vector<fs::path> docs = {kRoot / "README.md", kRoot / "CONTRIBUTING.md"};
    for (const auto& e : fs::recursive_directory_iterator(kRoot / "docs"))
        if (e.is_regular_file() && e.path().extension() == ".md") docs.push_back(e.path());
    return docs;
}

// GitHub's heading anchors: lower case, punctuation dropped except '-' and '_', spaces to '-'.
std::set<std::string> anchors_of(const std::string& markdown) {
    std::set<std::string> out;
    bool fenced = false;
    std::size_t start = 0;
    while (start < markdown.size()) {
        std::size_t end = markdown.find('\n', start);
        if (end == std::string::npos) end = markdown.size();
        const std::string line = markdown.substr(start, end - start);
        start = end + 1;
        if (line.rfind("```", 0) == 0) fenced = !fenced;
        if (fenced || line.empty() || line[0] != '#') continue;
        std::string title = line.substr(line.find_first_not_of('#'));
        std::string slug;
        for (unsigned char c : title) {
            if (std::isalnum(c) || c == '-' || c == '_' || c >= 0x80) slug += static_cast<char>(std::tolower(c));
            else if (c == ' ') slug += '-';
        }
        while (!slug.empty() && slug.front() == '-') slug.erase(slug.begin());
        std::string unique = slug;
        for (int k = 1; out.contains(unique); ++k) unique = slug + "-" + std::to_string(k);
        out.insert(unique);
    }
    return out;
}

bool inside_repository(const fs::path& p) {
    const fs::path c = fs::weakly_canonical(p);
    const auto [root_end, ignored] = std::mismatch(kRoot.begin(), kRoot.end(), c.begin(), c.end());
    return root_end == kRoot.end();
}

}  // namespace

TEST(Docs, EveryRelativeLinkResolvesInsideTheRepository) {
    const std::regex link(R"(\]\(([^)\s]+)\))");
    int checked = 0;
    for (const fs::path& doc : documents()) {
        const std::string text = read_text(doc);
        for (auto it = std::sregex_iterator(text.begin(), text.end(), link); it != std::sregex_iterator(); ++it) {
            const std::string target = (*it)[1];
            if (target.rfind("http://", 0) == 0 || target.rfind("https://", 0) == 0 || target.rfind("mailto:", 0) == 0)
                continue;
            const std::size_t hash = target.find('#');
            const std::string file = target.substr(0, hash);
            const fs::path resolved = file.empty() ? doc : doc.parent_path() / file;
            ++checked;
            EXPECT_TRUE(fs::exists(resolved)) << doc.filename() << ": " << target << " does not exist";
            EXPECT_TRUE(inside_repository(resolved)) << doc.filename() << ": " << target << " leaves the repository";
            if (hash != std::string::npos && fs::is_regular_file(resolved) && resolved.extension() == ".md") {
                const std::string anchor = target.substr(hash + 1);
                EXPECT_TRUE(anchors_of(read_text(resolved)).contains(anchor))
                    << doc.filename() << ": no heading '#" << anchor << "' in " << resolved.filename();
            }
        }
    }
    EXPECT_GT(checked, 50);  // the README and docs link each other; a parser that finds none is broken
}

// Paths written as code (`scenes/x.yaml`, `tests/test_x.cpp`) name files of the repository.
TEST(Docs, RepositoryPathsInCodeSpansExist) {
    const std::regex span(R"(`((?:scenes|src|tests|bench|scripts|docs|fuzz|shaders)/[A-Za-z0-9_./-]+)`)");
    int checked = 0;
    for (const fs::path& doc : documents()) {
        const std::string text = read_text(doc);
        for (auto it = std::sregex_iterator(text.begin(), text.end(), span); it != std::sregex_iterator(); ++it) {
            const std::string path = (*it)[1];
            ++checked;
            // A program is named by its source: `bench/work_precision` is bench/work_precision.cpp.
            EXPECT_TRUE(fs::exists(kRoot / path) || fs::exists(kRoot / (path + ".cpp")))
                << doc.filename() << ": `" << path << "` does not exist";
        }
    }
    EXPECT_GT(checked, 20);
}

// The project's specification is not part of the repository; the docs say what matters in their
// own words and cite the paper by its DOI.
TEST(Docs, NothingNamesAFileOutsideTheRepository) {
    std::vector<fs::path> files = documents();
    for (const char* dir : {"src", "tests", "scenes", "scripts", "bench", "fuzz"})
        for (const auto& e : fs::recursive_directory_iterator(kRoot / dir))
            if (e.is_regular_file() && e.file_size() < 1000000) files.push_back(e.path());
    files.push_back(kRoot / "CMakeLists.txt");
    for (const fs::path& f : files) {
        const std::string text = read_text(f);
        // Spelled in pieces, so that this file does not name them itself.
        for (const char* outside : {"physics" ".md", "contracts" ".md", "toolchain" ".md", "shared" "/seed",
                                    "shared" "/spec", ".." "/shared"})
            EXPECT_EQ(text.find(outside), std::string::npos) << f.lexically_relative(kRoot) << " names " << outside;
    }
}

// One source of truth for the scene keys: docs/scene-keys.md holds what `opendraw keys --markdown`
// prints from the loader's own key lists, and each entry says its type, default, range and meaning.
TEST(Docs, SceneKeyReferenceIsTheLoadersOwnAndCurrent) {
    const std::string doc = read_text(kRoot / "docs" / "scene-keys.md");
    const std::string begin = "<!-- BEGIN generated by opendraw keys --markdown: do not edit by hand -->\n";
    const std::size_t i = doc.find(begin), j = doc.find("<!-- END generated -->");
    ASSERT_NE(i, std::string::npos);
    ASSERT_NE(j, std::string::npos);
    EXPECT_EQ(doc.substr(i + begin.size(), j - i - begin.size()), opendraw::scene_keys_markdown())
        << "docs/scene-keys.md is stale: run bash scripts/keys.sh";
    const std::vector<opendraw::KeyReference> keys = opendraw::scene_key_reference();
    EXPECT_GT(keys.size(), 80u);
    std::set<std::string> seen;
    for (const auto& k : keys) {
        EXPECT_TRUE(seen.insert(k.key).second) << "twice: " << k.key;
        EXPECT_FALSE(k.type.empty()) << k.key;
        EXPECT_FALSE(k.default_value.empty()) << k.key;
        EXPECT_FALSE(k.valid.empty()) << k.key;
        EXPECT_FALSE(k.meaning.empty()) << k.key;
    }
}

// Every key of the reference is one the loader accepts, and every stated default of a single value
// loads as it is written: `--set key=<default>` on an empty scene is accepted.
TEST(Docs, EveryReferencedKeyLoadsAtItsDefault) {
    const fs::path dir = opendraw::testing::scratch_dir("key_defaults");
    opendraw::testing::write_text(dir / "empty.yaml", "{}\n");
    int checked = 0;
    for (const auto& k : opendraw::scene_key_reference()) {
        if (k.key.find(".N.") != std::string::npos || k.default_value.find(' ') != std::string::npos ||
            k.type == "text" || k.type == "list")
            continue;  // list entries, and defaults that are words ("auto (10 seulex, 4 gbs)", "the break strain")
        ++checked;
        try {
            (void)opendraw::load_scene((dir / "empty.yaml").string(), {k.key + "=" + k.default_value});
        } catch (const opendraw::SceneError& e) {
            ADD_FAILURE() << k.key << "=" << k.default_value << ": " << e.what();
        }
    }
    EXPECT_GT(checked, 60);
    fs::remove_all(dir);
}

// The usage is written once (cli.cpp); the README's command-line block is the same text.
TEST(Docs, ReadmeUsageIsTheHelpText) {
    std::string usage = opendraw::kUsage;
    usage.erase(0, std::string("usage: ").size());
    for (std::size_t at = 0; (at = usage.find("\n       ", at)) != std::string::npos;) usage.erase(at + 1, 7), ++at;
    const std::string readme = read_text(kRoot / "README.md");
    const std::size_t block = readme.find("```\nopendraw run ");
    ASSERT_NE(block, std::string::npos);
    const std::size_t start = block + 4, end = readme.find("```", start);
    EXPECT_EQ(readme.substr(start, end - start), usage);
}
