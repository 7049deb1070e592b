// OpenSubdiv error/warning callbacks routed to the MessageCapture of the calling thread.
#include "osd_messages.h"

#include <opensubdiv/far/error.h>

#include <cstdio>
#include <mutex>
#include <utility>

namespace hamstrip::subdiv::detail
{
namespace
{

namespace Far = OpenSubdiv::Far;

// Innermost capture of this thread. Thread-local, so that concurrent refine_uniform() calls
// each receive their own messages through the single process-global callback.
thread_local MessageCapture* t_capture = nullptr;

// A runaway warning source must not grow memory without bound; the first few tell the story.
constexpr size_t max_warnings = 32;

const char* error_type_name(Far::ErrorType type)
{
    switch (type)
    {
    case Far::FAR_NO_ERROR:
        return "no error";
    case Far::FAR_FATAL_ERROR:
        return "fatal error";
    case Far::FAR_INTERNAL_CODING_ERROR:
        return "internal coding error";
    case Far::FAR_CODING_ERROR:
        return "coding error";
    case Far::FAR_RUNTIME_ERROR:
        return "runtime error";
    }
    return "error";
}

// Messages are single sentences in practice; keep the promise of one-line errors regardless.
std::string one_line(const char* message)
{
    std::string s = message ? message : "";
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ')
        s.pop_back();
    return s;
}

void on_error(Far::ErrorType type, const char* message)
{
    std::string line = std::string("OpenSubdiv ") + error_type_name(type) + ": " + one_line(message);
    if (t_capture)
        t_capture->add_error(std::move(line));
    else
        std::fprintf(stderr, "hamstrip::subdiv: %s\n", line.c_str());
}

void on_warning(const char* message)
{
    std::string line = "OpenSubdiv warning: " + one_line(message);
    if (t_capture)
        t_capture->add_warning(std::move(line));
    else
        std::fprintf(stderr, "hamstrip::subdiv: %s\n", line.c_str());
}

void install_callbacks_once()
{
    // Far::Set*Callback is documented as not thread-safe: set both exactly once.
    static std::once_flag once;
    std::call_once(once,
                   []
                   {
                       Far::SetErrorCallback(on_error);
                       Far::SetWarningCallback(on_warning);
                   });
}

} // namespace

MessageCapture::MessageCapture() : outer_(t_capture)
{
    install_callbacks_once();
    t_capture = this;
}

MessageCapture::~MessageCapture()
{
    t_capture = outer_;
}

std::vector<std::string> MessageCapture::take_warnings()
{
    if (dropped_warnings_ > 0)
        warnings_.push_back(std::to_string(dropped_warnings_) + " more OpenSubdiv warnings dropped");
    dropped_warnings_ = 0;
    return std::exchange(warnings_, {});
}

void MessageCapture::add_error(std::string message)
{
    if (error_.empty()) error_ = std::move(message);
}

void MessageCapture::add_warning(std::string message)
{
    if (warnings_.size() < max_warnings)
        warnings_.push_back(std::move(message));
    else
        ++dropped_warnings_;
}

} // namespace hamstrip::subdiv::detail
