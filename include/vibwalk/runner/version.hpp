// Build provenance: git commit (CMake's VIBWALK_GIT_COMMIT), version, Bullet version.
// summary.json's provenance, vibwalk.__version__ and vibwalk.commit in Python.
#pragma once

namespace vibwalk::runner {

const char* vibwalk_git_commit();
const char* vibwalk_version();
const char* bullet_version();

}  // namespace vibwalk::runner
