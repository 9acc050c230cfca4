#pragma once

namespace opendraw {

// `opendraw diff A.png B.png [--tolerance T] [--out DIFF.png]`; args exclude "opendraw diff".
// Exit 0 within tolerance, 1 above it, 2 on unreadable input, size mismatch or bad flags.
int diff_command(int argc, char** argv);

}  // namespace opendraw
