//! README.md shows examples/readme.rs verbatim (its first rust block), as the
//! repository's README does (tests/check-readme-example.sh); the doc tests
//! compile and run every block.
#[test]
fn readme_shows_the_example_verbatim() {
    let dir = env!("CARGO_MANIFEST_DIR");
    let readme = std::fs::read_to_string(format!("{dir}/README.md")).unwrap();
    let example = std::fs::read_to_string(format!("{dir}/examples/readme.rs")).unwrap();
    let block = readme.split("```rust\n").nth(1).and_then(|rest| rest.split("```\n").next());
    assert_eq!(block, Some(example.as_str()), "README.md's first rust block is not examples/readme.rs");
}
