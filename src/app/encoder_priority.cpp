#include "app/encoder_priority.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace opendraw {

void lower_this_threads_priority_for_encoding() {
    constexpr int kEncoderNice = 10;
    // On Linux PRIO_PROCESS with a thread id sets that thread's nice value alone.
    (void)setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kEncoderNice);
}

}  // namespace opendraw
