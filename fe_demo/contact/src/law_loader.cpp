#include "fe_demo/contact/law_loader.hpp"

#include "friction_law/runtime/json_limits.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <fstream>

namespace fe_demo::contact {
namespace {

// Long enough for the C API's one-line messages (file, field, value).
using MessageBuffer = std::array<char, 1024>;

std::string origin_of(const std::string& path) { return "law file '" + path + "'"; }

void require_matching_abi(const std::string& path) {
  if (friction_law_abi_version() != FRICTION_LAW_ABI_VERSION)
    throw LawLoadError(origin_of(path) + ": libstatic_friction has ABI version " +
                       std::to_string(friction_law_abi_version()) + ", this program was built for " +
                       std::to_string(FRICTION_LAW_ABI_VERSION));
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text;
  if (!in || !friction_law::runtime::read_json_text(in, text)) throw LawLoadError(origin_of(path) + ": cannot be read");
  return text;
}

// The law text with its limiting displacement removed. The schema makes "delta_l" optional
// for every kind, and its absence means "no limiting displacement", so deleting the key is
// the whole change; the rest is checked by the C API as usual.
std::string without_limiting_displacement(const std::string& text, const std::string& path) {
  if (const std::string why = friction_law::runtime::json_limits_violation(text); !why.empty())
    throw LawLoadError(origin_of(path) + ": refused: the text " + why);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw LawLoadError(origin_of(path) + ": not valid JSON (" + e.what() + ")");
  }
  if (doc.is_object()) doc.erase("delta_l");
  return doc.dump();
}

LawHandle load_checked(int status, friction_law_law* law, const MessageBuffer& message) {
  LawHandle handle(law);
  if (status != FRICTION_LAW_OK || !handle)
    throw LawLoadError(std::string(message.data()) + " (" + friction_law_status_name(status) + ")");
  return handle;
}

} // namespace

LawHandle load_law(const std::string& path, bool with_limiting_displacement) {
  require_matching_abi(path);
  MessageBuffer message{};
  friction_law_law* law = nullptr;
  if (with_limiting_displacement) {
    const int status = friction_law_load_file(path.c_str(), &law, message.data(), message.size());
    return load_checked(status, law, message);
  }
  const std::string text = without_limiting_displacement(read_text(path), path);
  const std::string origin = origin_of(path) + " (without delta_l)";
  const int status =
      friction_law_load_string(text.data(), text.size(), origin.c_str(), &law, message.data(), message.size());
  return load_checked(status, law, message);
}

} // namespace fe_demo::contact
