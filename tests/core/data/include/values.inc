FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      valuesInc;
    note        "must not replace the includer's header";
}

fromInclude 42;
before      2;
