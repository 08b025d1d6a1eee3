/* The tests' one mfp_allocator: it counts what the library asks for, keeps
   every live block with its size (so a free of a block it never gave, of one
   already freed, or with another size than allocated is caught), and can be
   told to refuse, from now on or after a number of further grants. New blocks
   are filled with 0xCD, so nothing may rely on fresh memory being zero. */
#ifndef MFP_COUNTING_ALLOCATOR_H
#define MFP_COUNTING_ALLOCATOR_H

#include <stddef.h>

#include "mfp.h"

#define COUNTING_ALLOCATOR_MAX_BLOCKS 512

typedef struct counting_allocator {
    long allocs, frees;  /* requests granted, and frees of granted blocks */
    long refused;        /* requests refused (refuse, fail_after or an odd request) */
    long live_bytes;     /* granted and not yet freed */
    int live_blocks;
    long bad_frees;      /* a block not live here, or freed with another size */
    long odd_requests;   /* size 0, or an alignment not a power of two up to 16: refused */
    int refuse;          /* set: refuse every request */
    long fail_after;     /* -1: no limit; else grant this many more requests, then refuse */
    struct counted_block {
        void *user, *raw;
        size_t size;
    } blocks[COUNTING_ALLOCATOR_MAX_BLOCKS];
} counting_allocator;

/* Resets c (granting everything) and returns an allocator that counts in it. */
mfp_allocator counting_allocator_make(counting_allocator *c);
/* NULL when every block was freed, each with its size, and no request was
   odd; else what is wrong. */
const char *counting_allocator_problem(const counting_allocator *c);
/* Frees whatever is still live (after a leak was seen), so that one leak is
   reported once. */
void counting_allocator_release(counting_allocator *c);

/* create(allocator, user, out) with the allocator refusing after k grants, for
   k = 0, 1, ... until it succeeds (it must, within 16): each refusal must be
   MFP_ERR_NO_MEMORY with *out untouched and nothing left allocated, and a
   success needs k > 0; destroy(*out) then. For cmocka tests. */
typedef mfp_status (*refusable_create)(const mfp_allocator *a, void *user, void **out);
void assert_created_despite_refusals(refusable_create create, void (*destroy)(void *), void *user);

/* In a cmocka test: fails, naming the problem, unless c is clean. */
#define assert_allocator_clean(c)                                          \
    do {                                                                   \
        const char *allocator_problem_ = counting_allocator_problem(c);    \
        if (allocator_problem_) fail_msg("allocator: %s", allocator_problem_); \
    } while (0)

#endif
