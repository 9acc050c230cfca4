// Which picture the renderer draws: the one name the scene (render.view: side | 3d) and the
// renderer share.
#pragma once

namespace opendraw {

enum class ViewKind {
    side,     // the machine's side view, to scale
    three_d,  // a section of the width in perspective, the rolls see-through
};

}  // namespace opendraw
