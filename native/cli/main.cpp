// Placeholder until the command-line tool lands: keeps the target buildable.
int main() { return 1; }
