// Compiles the generated parser (src/parser.c, committed) into this crate.
fn main() {
    let src = std::path::Path::new("src");
    let mut build = cc::Build::new();
    build
        .std("c11")
        .include(src)
        .file(src.join("parser.c"))
        // Generated code: its warnings are not ours to fix.
        .warnings(false);
    build.compile("tree-sitter-contact");
    println!("cargo:rerun-if-changed=src/parser.c");
    println!("cargo:rerun-if-changed=src/tree_sitter/parser.h");
}
