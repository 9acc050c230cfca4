#include "scene/yaml_documents.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <sstream>

namespace opendraw {

namespace {

// Counts documents and remembers where the second one starts; ignores everything else.
struct DocumentCounter final : YAML::EventHandler {
    int documents = 0;
    YAML::Mark first_start, second_start;
    void OnDocumentStart(const YAML::Mark& mark) override {
        if (++documents == 1) first_start = mark;
        if (documents == 2) second_start = mark;
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
};

}  // namespace

YamlDocuments read_yaml_documents(const std::string& text) {
    YamlDocuments out;
    out.first = YAML::Load(text);
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    // At most two rounds: the bug is a round that consumes nothing and reports success.
    for (int round = 0; round < 2 && parser.HandleNextDocument(counter); ++round) {
    }
    if (counter.documents >= 2) {
        // A second "document" where the first began is the bug's round that consumed nothing.
        if (counter.second_start.pos == counter.first_start.pos)
            throw YAML::ParserException(counter.first_start, "unexpected token at the start of a document");
        out.second = counter.second_start;
    }
    return out;
}

}  // namespace opendraw
