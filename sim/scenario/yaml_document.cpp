// load_single_document: the one YAML document of a scenario file (or of its base: file), with yaml-cpp's
// failures turned into located errors that say what is wrong.
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

namespace {

// Where a document starts and where its first node is (a second document is reported at its first node).
class DocumentMarks : public YAML::EventHandler {
 public:
  YAML::Mark start, first_node;

  void OnDocumentStart(const YAML::Mark& m) override { start = m; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { node(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& m) {
    if (!seen_) first_node = m;
    seen_ = true;
  }
  bool seen_ = false;
};

SourceLocation at(const std::string& file, const YAML::Mark& m) { return {file, m.line + 1, m.column + 1}; }

}  // namespace

YAML::Node load_single_document(const std::string& text, const std::string& file) {
  try {
    // One scenario per file: a second document (after '---') would otherwise be ignored without a word. The
    // documents are counted here rather than by YAML::LoadAll, which never returns on a ',' outside brackets
    // (yaml-cpp 0.7 hands out the same empty document forever): a document that starts no further than the
    // one before is that stray token.
    std::istringstream in(text);
    YAML::Parser parser(in);
    std::vector<DocumentMarks> documents;
    while (documents.size() < 3) {  // a third look: a stray token right after a document starts one of its own
      DocumentMarks doc;
      if (!parser.HandleNextDocument(doc)) break;
      if (!documents.empty() && doc.start.pos <= documents.back().start.pos) {
        const auto pos = static_cast<std::size_t>(doc.start.pos);
        throw ScenarioError(at(file, doc.start), "invalid YAML: unexpected '" +
                                                     (pos < text.size() ? text.substr(pos, 1) : std::string()) +
                                                     "' outside a [ ] or { } collection");
      }
      documents.push_back(doc);
    }
    if (documents.size() > 1)
      throw ScenarioError(at(file, documents[1].first_node),
                          "a second YAML document: a scenario file holds one (remove the '---' and what follows)");
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this is "bad file", which says neither what nor why.
    throw ScenarioError(at(file, e.mark), "invalid YAML: nested too deeply (the parser stops at depth " +
                                              std::to_string(e.depth()) + "; a scenario needs a few levels)");
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(at(file, e.mark), "invalid YAML: " + e.msg);
  }
}

}  // namespace smartobj::sim::scenario
