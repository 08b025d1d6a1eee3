#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "counting_allocator.h"

/* Over-allocates by the alignment and aligns by hand: the same code on every
   platform (posix_memalign is not everywhere), and `raw` is what free takes. */
static void *counting_alloc(size_t size, size_t align, void *user) {
    counting_allocator *c = (counting_allocator *)user;
    const int odd = size == 0 || align == 0 || align > 16 || (align & (align - 1)) != 0;
    if (odd) ++c->odd_requests;
    if (odd || c->refuse || c->fail_after == 0 || c->live_blocks == COUNTING_ALLOCATOR_MAX_BLOCKS) {
        ++c->refused;
        return NULL;
    }
    if (align < sizeof(void *)) align = sizeof(void *);
    unsigned char *raw = (unsigned char *)malloc(size + align);
    if (!raw) return NULL;
    if (c->fail_after > 0) --c->fail_after;
    void *p = (void *)(((uintptr_t)raw + align - 1) & ~(uintptr_t)(align - 1));
    memset(p, 0xCD, size);
    struct counted_block *b = &c->blocks[c->live_blocks++];
    b->user = p, b->raw = raw, b->size = size;
    ++c->allocs;
    c->live_bytes += (long)size;
    return p;
}

static void counting_free(void *ptr, size_t size, void *user) {
    counting_allocator *c = (counting_allocator *)user;
    for (int i = 0; i < c->live_blocks; ++i) {
        struct counted_block *b = &c->blocks[i];
        if (b->user != ptr) continue;
        if (b->size != size) ++c->bad_frees;
        c->live_bytes -= (long)b->size;
        free(b->raw);
        *b = c->blocks[--c->live_blocks];
        ++c->frees;
        return;
    }
    ++c->bad_frees; /* not ours, or freed twice */
}

mfp_allocator counting_allocator_make(counting_allocator *c) {
    memset(c, 0, sizeof *c);
    c->fail_after = -1;
    mfp_allocator a = {counting_alloc, counting_free, c};
    return a;
}

const char *counting_allocator_problem(const counting_allocator *c) {
    if (c->live_blocks != 0 || c->allocs != c->frees || c->live_bytes != 0) return "a block was never freed";
    if (c->bad_frees != 0) return "a free of a block not allocated here, or with another size";
    if (c->odd_requests != 0) return "a request of size 0 or of an odd alignment";
    return NULL;
}

void counting_allocator_release(counting_allocator *c) {
    for (int i = 0; i < c->live_blocks; ++i) free(c->blocks[i].raw);
    c->live_blocks = 0;
    c->live_bytes = 0;
}

void assert_created_despite_refusals(refusable_create create, void (*destroy)(void *), void *user) {
    int created = 0;
    for (long k = 0; k < 16 && !created; ++k) {
        counting_allocator counts;
        const mfp_allocator a = counting_allocator_make(&counts);
        counts.fail_after = k;
        void *const untouched = &counts;
        void *out = untouched;
        const mfp_status s = create(&a, user, &out);
        if (s == MFP_OK) {
            assert_true(k > 0); /* it cannot be made of nothing */
            created = 1;
            destroy(out);
        } else {
            assert_int_equal(s, MFP_ERR_NO_MEMORY);
            assert_ptr_equal(out, untouched);
        }
        assert_allocator_clean(&counts);
    }
    assert_true(created);
}
