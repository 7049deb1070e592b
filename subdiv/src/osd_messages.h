// Capture of OpenSubdiv's error and warning messages for the refine_uniform() call that raised them.
#pragma once

#include <string>
#include <vector>

namespace hamstrip::subdiv::detail
{

// While alive, collects the OpenSubdiv messages raised on the constructing thread.
//
// OpenSubdiv reports problems only through two process-global callbacks, which default to
// printf (stdout). The first capture installs hamstrip's callbacks, once per process; they hand
// each message to the innermost capture of the calling thread (OpenSubdiv calls them
// synchronously from the failing function) and to stderr when the thread has none.
//
// The cage checks pre-empt every error TopologyRefinerFactory::Create is known to raise (no
// vertices or faces, face size or valence over 65535), so on a checked cage this is a safety
// net: whatever OpenSubdiv might still report becomes refine_uniform()'s error, never output.
class MessageCapture
{
  public:
    MessageCapture();
    ~MessageCapture();
    MessageCapture(const MessageCapture&) = delete;
    MessageCapture& operator=(const MessageCapture&) = delete;

    bool has_error() const { return !error_.empty(); }
    // The first error, as one line prefixed with its OpenSubdiv error type.
    const std::string& error() const { return error_; }
    // The warnings so far (at most a few dozen, then a line counting the rest); clears them.
    std::vector<std::string> take_warnings();

    // Called by the callbacks.
    void add_error(std::string message);
    void add_warning(std::string message);

  private:
    MessageCapture* outer_;
    std::string error_;
    std::vector<std::string> warnings_;
    size_t dropped_warnings_ = 0;
};

} // namespace hamstrip::subdiv::detail
