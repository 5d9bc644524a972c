// Counts live heap bytes, so `--max-memory` can be enforced by the budget.
#[global_allocator]
static ALLOC: contact_lint::algebra::budget::CountingAlloc =
    contact_lint::algebra::budget::CountingAlloc;

fn main() {
    std::process::exit(contact_lint::cli::main());
}
