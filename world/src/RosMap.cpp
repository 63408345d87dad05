#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "bgonav/world/TextFile.h"
#include "bgonav/world/YamlFields.h"
#include "bgonav/world/OccupancyGrid.h"

namespace bgonav
{
    namespace
    {
        /** \brief A PGM image: pixel (col, row) with row 0 at the top, values 0..maxValue. */
        struct GrayImage
        {
            int width{0};
            int height{0};
            int maxValue{255};
            std::vector<int> pixels;
        };

        class PgmReader
        {
        public:
            PgmReader(std::string file, std::string bytes, double maxCells)
              : file_(std::move(file)), bytes_(std::move(bytes)), maxCells_(maxCells)
            {
            }

            GrayImage read()
            {
                if (bytes_.size() < 2 || bytes_[0] != 'P' || (bytes_[1] != '5' && bytes_[1] != '2'))
                    throw InputError(file_, "magic", "not a PGM image: expected 'P5' (binary) or 'P2' (ASCII)");
                const bool binary = bytes_[1] == '5';
                pos_ = 2;
                GrayImage image;
                image.width = headerInteger("width");
                image.height = headerInteger("height");
                image.maxValue = headerInteger("maxval");
                if (image.maxValue > 65535)
                    throw InputError(file_, "maxval", "must be at most 65535, got " + std::to_string(image.maxValue));
                requireWithinLimit(file_, "width", "width x height = " + std::to_string(image.width) + " x " +
                                                       std::to_string(image.height) + " pixels",
                                   double(image.width) * double(image.height), maxCells_, "max_cells");
                const std::size_t count = std::size_t(image.width) * image.height;
                requirePixelBytes(binary, count, image.maxValue > 255 ? 2 : 1);
                image.pixels.resize(count);
                if (binary)
                    readBinary(image, count);
                else
                    readAscii(image, count);
                return image;
            }

        private:
            /** \brief The header's pixel count against the bytes left, before the raster is allocated: binary
                pixels take 1 or 2 bytes each, ASCII ones at least a digit and a separator (the last one none). */
            void requirePixelBytes(bool binary, std::size_t count, std::size_t bytesPerPixel) const
            {
                const std::size_t available = pos_ < bytes_.size() ? bytes_.size() - pos_ : 0;
                const double needed = binary ? double(count) * double(bytesPerPixel) + 1.0 : 2.0 * double(count) - 1.0;
                if (double(available) < needed)
                    throw InputError(file_, "pixels", "truncated: the header promises " + std::to_string(count) +
                                                          " pixels, the file holds " + std::to_string(available) +
                                                          " bytes after it");
            }

            void skipSpaceAndComments()
            {
                while (pos_ < bytes_.size())
                {
                    const char c = bytes_[pos_];
                    if (c == '#')
                    {
                        while (pos_ < bytes_.size() && bytes_[pos_] != '\n')
                            ++pos_;
                    }
                    else if (std::isspace(static_cast<unsigned char>(c)))
                        ++pos_;
                    else
                        return;
                }
            }

            bool readInteger(long &value)
            {
                skipSpaceAndComments();
                const std::size_t start = pos_;
                value = 0;
                while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_])))
                {
                    value = value * 10 + (bytes_[pos_] - '0');
                    if (value > 100000000)
                        return false;
                    ++pos_;
                }
                const bool endsCleanly =
                    pos_ >= bytes_.size() || std::isspace(static_cast<unsigned char>(bytes_[pos_])) ||
                    bytes_[pos_] == '#';
                return pos_ > start && endsCleanly;
            }

            int headerInteger(const std::string &field)
            {
                long value = 0;
                if (!readInteger(value) || value <= 0)
                    throw InputError(file_, field, "malformed PGM header: expected a positive integer");
                return int(value);
            }

            void readBinary(GrayImage &image, std::size_t count)
            {
                // Exactly one whitespace byte separates maxval from the raster.
                if (pos_ >= bytes_.size())
                    throw InputError(file_, "pixels", "truncated: no pixel data after the header");
                ++pos_;
                const std::size_t bytesPerPixel = image.maxValue > 255 ? 2 : 1;
                const std::size_t available = bytes_.size() - pos_;
                if (available < count * bytesPerPixel)
                    throw InputError(file_, "pixels", "truncated: expected " + std::to_string(count * bytesPerPixel) +
                                                          " bytes of pixels, found " + std::to_string(available));
                const auto *data = reinterpret_cast<const unsigned char *>(bytes_.data() + pos_);
                for (std::size_t i = 0; i < count; ++i)
                {
                    const int value = bytesPerPixel == 1 ? data[i] : (data[2 * i] << 8) | data[2 * i + 1];
                    if (value > image.maxValue)
                        throw InputError(file_, "pixels", "pixel " + std::to_string(i) + " exceeds maxval");
                    image.pixels[i] = value;
                }
            }

            void readAscii(GrayImage &image, std::size_t count)
            {
                for (std::size_t i = 0; i < count; ++i)
                {
                    long value = 0;
                    skipSpaceAndComments();
                    if (pos_ >= bytes_.size())
                        throw InputError(file_, "pixels", "truncated: expected " + std::to_string(count) +
                                                              " pixels, found " + std::to_string(i));
                    if (!readInteger(value) || value > image.maxValue)
                        throw InputError(file_, "pixels", "pixel " + std::to_string(i) +
                                                              " is not an integer in [0, maxval]");
                    image.pixels[i] = int(value);
                }
            }

            std::string file_;
            std::string bytes_;
            std::size_t pos_{0};
            double maxCells_;
        };
    }  // namespace

    OccupancyGrid loadRosMap(const std::string &yamlFile, const InputLimits &limits)
    {
        const YAML::Node root = loadYamlFile(yamlFile, limits.maxFileBytes);
        YamlFields fields(yamlFile, root);

        const std::string image = fields.requiredString("image");
        const double resolution = fields.requiredPositive("resolution");
        detail::requireCellSize(yamlFile, "resolution", resolution);
        const std::vector<double> origin = fields.requiredNumbers("origin", {3});
        if (std::abs(origin[2]) > 1e-9)
            throw InputError(yamlFile, "origin", "rotated maps (yaw " + detail::formatNumber(origin[2]) +
                                                     ") are not supported; the yaw must be 0");
        const double occupiedThreshold = fields.optionalNumberIn("occupied_thresh", 0.65, 0.0, 1.0);
        const double freeThreshold = fields.optionalNumberIn("free_thresh", 0.196, 0.0, 1.0);
        if (freeThreshold > occupiedThreshold)
            throw InputError(yamlFile, "free_thresh", "must not exceed occupied_thresh");
        const bool negate = fields.optionalFlag("negate", false);
        const std::string mode = fields.optionalString("mode", "trinary");
        if (mode != "trinary" && mode != "scale")
            throw InputError(yamlFile, "mode", "expected 'trinary' or 'scale', got '" + mode + "'");

        const std::string imageFile = detail::resolveRelative(yamlFile, image);
        std::string bytes;
        try
        {
            bytes = detail::readWholeFile(imageFile, limits.maxFileBytes);
        }
        catch (const InputError &e)
        {
            throw InputError(yamlFile, "image", "cannot read image '" + imageFile + "': " + e.reason());
        }
        const GrayImage pgm = PgmReader(imageFile, std::move(bytes), limits.maxCells).read();
        for (int a = 0; a < 2; ++a)
            if (!(std::abs(origin[std::size_t(a)]) <= kMaxCoordinate))
                throw InputError(yamlFile, "origin", "coordinates must lie within +-" +
                                                         detail::formatNumber(kMaxCoordinate) + " m");
        detail::requireExtent(yamlFile, "resolution", "width x resolution", double(pgm.width) * resolution);
        detail::requireExtent(yamlFile, "resolution", "height x resolution", double(pgm.height) * resolution);

        OccupancyGrid grid;
        grid.width = pgm.width;
        grid.height = pgm.height;
        grid.resolution = resolution;
        grid.origin = Eigen::Vector2d(origin[0], origin[1]);
        grid.imageFile = imageFile;
        grid.occupied.assign(std::size_t(pgm.width) * pgm.height, 0);
        for (int imageRow = 0; imageRow < pgm.height; ++imageRow)
        {
            // Image row 0 is the top of the map; grid row 0 is the bottom (ROS convention).
            const int gridRow = pgm.height - 1 - imageRow;
            for (int col = 0; col < pgm.width; ++col)
            {
                const double value = double(pgm.pixels[std::size_t(imageRow) * pgm.width + col]) / pgm.maxValue;
                // map_server: dark means occupied unless negate is set.
                const double occupancy = negate ? value : 1.0 - value;
                const bool isFree = occupancy < freeThreshold;
                // Occupied (> occupied_thresh) and unknown (in between) both block.
                grid.occupied[std::size_t(gridRow) * pgm.width + col] = isFree ? 0 : 1;
            }
        }
        return grid;
    }
}  // namespace bgonav
