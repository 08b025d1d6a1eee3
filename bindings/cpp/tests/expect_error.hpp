// expect_error, shared by the C++ binding's exception-using suites.
#ifndef MFP_CPP_TESTS_EXPECT_ERROR_HPP
#define MFP_CPP_TESTS_EXPECT_ERROR_HPP

#include <cstring>

#include <mfp.hpp>

// Fails the test unless fn throws mfp::Error with that status, named in its message.
template <class F>
void expect_error(F &&fn, mfp_status status) {
    try {
        fn();
    } catch (const mfp::Error &e) {
        assert_int_equal(e.status(), status);
        assert_string_equal(e.name(), mfp_status_name(status));
        assert_non_null(std::strstr(e.what(), mfp_status_name(status)));
        return;
    }
    fail_msg("no mfp::Error %s", mfp_status_name(status));
}

#endif
