#pragma once
// The message of the std::invalid_argument that make() throws; a test
// failure (and "") when it throws none.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

inline std::string invalidArgument(const std::function<void()>& make)
{
    try
    {
        make();
    }
    catch (const std::invalid_argument& err)
    {
        return err.what();
    }
    ADD_FAILURE() << "no std::invalid_argument thrown";
    return "";
}
