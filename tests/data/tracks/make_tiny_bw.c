/* Writes tiny.bw, the bigWig fixture of tests/core/track/track_test.cpp, with
   libBigWig (Debian libbigwig-dev):
   cc make_tiny_bw.c -lBigWig -o /tmp/make_tiny_bw && /tmp/make_tiny_bw tiny.bw
   chr1 (1,000 bp): [0,100) 1.0, [100,200) 3.0; chr2 (500 bp): [10,20) 5.0. */
#define NOCURL
#include <bigWig.h>

int main(int argc, char** argv) {
    if (argc != 2 || bwInit(1 << 17)) return 1;
    char mode[] = "w";
    bigWigFile_t* fp = bwOpen(argv[1], NULL, mode);
    if (!fp || bwCreateHdr(fp, 0)) return 1;
    const char* names[] = {"chr1", "chr2"};
    uint32_t lengths[] = {1000, 500};
    fp->cl = bwCreateChromList(names, lengths, 2);
    if (!fp->cl || bwWriteHdr(fp)) return 1;
    const char* c1[] = {"chr1", "chr1"};
    uint32_t s1[] = {0, 100}, e1[] = {100, 200};
    float v1[] = {1.0f, 3.0f};
    if (bwAddIntervals(fp, c1, s1, e1, v1, 2)) return 1;
    const char* c2[] = {"chr2"};
    uint32_t s2[] = {10}, e2[] = {20};
    float v2[] = {5.0f};
    if (bwAddIntervals(fp, c2, s2, e2, v2, 1)) return 1;
    bwClose(fp);
    bwCleanup();
    return 0;
}
