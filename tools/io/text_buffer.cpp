// The string sink of text_buffer.h.
#include "text_buffer.h"

#include "big_buffers.h"

namespace hamstrip::io::detail
{

TextSink appending_to(std::string& out, size_t bound)
{
    reserve_huge(out, out.size() + bound);
    return [&out](std::string_view block)
    {
        out.append(block);
        return true;
    };
}

} // namespace hamstrip::io::detail
