x 1;

#inclde "typo.inc"
