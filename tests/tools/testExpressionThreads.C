// sph::Expression evaluated concurrently must give the serial results.
#include "expressions/Expression.H"

#include <gtest/gtest.h>
#include <omp.h>

#include <thread>
#include <vector>

using sph::Expression;
using sph::Vector;

namespace
{

constexpr int nPoints = 20000;
// More threads than cores on purpose: threads are then preempted in the
// middle of evaluations, which is where a shared parser would go wrong.
constexpr int nThreads = 8;

Vector point(int i)
{
    return Vector(0.001 * i, 1.0 - 0.0005 * i, 0.25 * (i % 7));
}

} // namespace


TEST(ExpressionThreads, OpenMPLoopMatchesSerial)
{
    const Expression p("rho0*g*(H - y) + x*z", {{"rho0", 1000.0}, {"g", 9.81}, {"H", 2.0}});
    const Expression u("sin(pi*x)*cos(pi*y), -cos(pi*x)*sin(pi*y), z*t");

    std::vector<double> serialP(nPoints), serialU(3 * nPoints);
    for (int i = 0; i < nPoints; ++i)
    {
        serialP[i] = p.value(point(i));
        u.evaluate(point(i), 0.1 * i, &serialU[3 * i], 3);
    }

    std::vector<double> parallelP(nPoints, -1), parallelU(3 * nPoints, -1);
    int threadsSeen = 0;
    #pragma omp parallel num_threads(nThreads)
    {
        #pragma omp single
        threadsSeen = omp_get_num_threads();

        // Both expressions in the same loop: each thread switches engines
        // on every call.
        #pragma omp for schedule(dynamic, 16)
        for (int i = 0; i < nPoints; ++i)
        {
            parallelP[i] = p.value(point(i));
            u.evaluate(point(i), 0.1 * i, &parallelU[3 * i], 3);
        }
    }
    EXPECT_GT(threadsSeen, 1);

    for (int i = 0; i < nPoints; ++i)
    {
        ASSERT_EQ(parallelP[i], serialP[i]) << "point " << i;
        for (int c = 0; c < 3; ++c)
        {
            ASSERT_EQ(parallelU[3 * i + c], serialU[3 * i + c]) << "point " << i << " component " << c;
        }
    }
}

TEST(ExpressionThreads, ExpressionsCreatedInsideParallelRegion)
{
    // Construction (which compiles a parser) may also happen concurrently.
    std::vector<double> got(nThreads * 100, -1);
    #pragma omp parallel for num_threads(nThreads)
    for (int i = 0; i < nThreads * 100; ++i)
    {
        const Expression e("a*x + b", {{"a", double(i)}, {"b", 1.0}});
        got[i] = e.value(Vector(2, 0, 0));
    }
    for (int i = 0; i < nThreads * 100; ++i)
    {
        ASSERT_EQ(got[i], 2.0 * i + 1.0) << i;
    }
}

TEST(ExpressionThreads, PlainThreadsShareOneExpression)
{
    const Expression e("x*x - y");
    std::vector<double> sums(nThreads, 0);
    std::vector<std::thread> threads;
    for (int k = 0; k < nThreads; ++k)
    {
        threads.emplace_back([&, k] {
            double s = 0;
            for (int i = 0; i < nPoints; ++i)
            {
                s += e.value(point(i));
            }
            sums[k] = s;
        });
    }
    for (auto& th : threads)
    {
        th.join();
    }
    double serial = 0;
    for (int i = 0; i < nPoints; ++i)
    {
        serial += e.value(point(i));
    }
    for (int k = 0; k < nThreads; ++k)
    {
        EXPECT_EQ(sums[k], serial) << "thread " << k;
    }
}
