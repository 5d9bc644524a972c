fn main() {
    std::process::exit(contact_lint::cli::main());
}
