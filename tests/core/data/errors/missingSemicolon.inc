// an included file with an error on line 3
x 1;
y 2
