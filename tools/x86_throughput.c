/* Throughput of the vector instructions the shading kernel is made of, on this x86_64 CPU:
 * 12 independent registers per instruction (more than any latency needs), so each figure is
 * how many such instructions one core retires per second. BENCHMARKS.md quotes it.
 *
 *   gcc -O2 tools/x86_throughput.c -o /tmp/x86_throughput && taskset -c 0 /tmp/x86_throughput
 *
 * Needs AVX-512 F for the zmm rows (the program assumes it; check /proc/cpuinfo first). */
#include <stdio.h>
#include <time.h>

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

/* One instruction on registers 2..13 with register 1 as the other operand(s). */
#define X12(I, R)                                                                      \
    I " %%" R "1,%%" R "2\n" I " %%" R "1,%%" R "3\n" I " %%" R "1,%%" R "4\n"        \
    I " %%" R "1,%%" R "5\n" I " %%" R "1,%%" R "6\n" I " %%" R "1,%%" R "7\n"        \
    I " %%" R "1,%%" R "8\n" I " %%" R "1,%%" R "9\n" I " %%" R "1,%%" R "10\n"       \
    I " %%" R "1,%%" R "11\n" I " %%" R "1,%%" R "12\n" I " %%" R "1,%%" R "13\n"

#define RUN(NAME, BODY, ITERS)                                                         \
    do {                                                                               \
        long n = (ITERS);                                                              \
        double t = now();                                                              \
        __asm__ volatile("vbroadcastss %1,%%zmm1\n"                                    \
                         "1:\n" BODY "dec %0\njnz 1b\n"                                \
                         : "+r"(n)                                                     \
                         : "m"(one)                                                    \
                         : "xmm1", "xmm2", "xmm3", "xmm4", "xmm5", "xmm6", "xmm7",     \
                           "xmm8", "xmm9", "xmm10", "xmm11", "xmm12", "xmm13", "cc");  \
        double dt = now() - t;                                                         \
        printf("%-22s %7.3f ns per instruction, %6.2f G/s\n", NAME,                    \
               dt / (ITERS) / 12 * 1e9, (ITERS) * 12 / dt / 1e9);                      \
    } while (0)

int main(void) {
    static const float one = 1.0f;
    /* Warm up: the first AVX-512 instructions may run at a lower clock. */
    RUN("(warm-up)", X12("vfmadd231ps %%zmm1,", "zmm"), 50000000L);
    RUN("vfmadd231ps zmm", X12("vfmadd231ps %%zmm1,", "zmm"), 20000000L);
    RUN("vfmadd231ps ymm", X12("vfmadd231ps %%ymm1,", "ymm"), 20000000L);
    RUN("vmulps zmm", X12("vmulps %%zmm1,", "zmm"), 20000000L);
    RUN("vaddps zmm", X12("vaddps %%zmm1,", "zmm"), 20000000L);
    RUN("vdivps zmm", X12("vdivps %%zmm1,", "zmm"), 2000000L);
    RUN("vdivps ymm", X12("vdivps %%ymm1,", "ymm"), 2000000L);
    RUN("vsqrtps zmm", X12("vsqrtps", "zmm"), 2000000L);
    RUN("vsqrtps ymm", X12("vsqrtps", "ymm"), 2000000L);
    return 0;
}
