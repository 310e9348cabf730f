x 1;
sub
{
    y 2;
