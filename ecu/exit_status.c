/* Proves that a target program's exit status reaches CTest through QEMU's semihosting. */
int main(void);

int main(void)
{
    return 3;
}
