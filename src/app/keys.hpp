// opendraw keys: the reference of every scene key, from the loader's own key lists.
#pragma once

#include <string>

namespace opendraw {

// The reference as a Markdown table (docs/scene-keys.md holds this text between its markers).
std::string scene_keys_markdown();

// `opendraw keys [--markdown]`: aligned text on a terminal, or the Markdown table. Exit 0, or 2 on
// an unknown option.
int keys_command(int argc, const char* const* argv);

}  // namespace opendraw
