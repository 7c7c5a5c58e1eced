// SPDX-License-Identifier: MIT
// consumer CLIP.amc: prints "<frames> frames" for a clip read by the installed core.
#include "core/io/clip_loader.h"

#include <cstdio>
#include <exception>

int main(int argc, char* argv[])
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: consumer CLIP.amc\n");
        return 2;
    }
    try {
        const motioncuts::Clip clip = motioncuts::loadClip(argv[1]);
        std::printf("%d frames\n", clip.motion.frameCount());
    } catch (const std::exception& error) {
        std::fprintf(stderr, "consumer: %s\n", error.what());
        return 1;
    }
    return 0;
}
