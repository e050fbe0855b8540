/**
 * bccXML.h: the small XML reader of the VTI pre-check (bccVTIFormat.h):
 * elements, attributes and text, enough for what VTK's writers produce; no
 * DTD, no entities but the five predefined ones and character references,
 * a bounded nesting depth and bounded attributes (MaxAttributeBytes each,
 * MaxAttributes per element), so that a hostile header is refused before any
 * stock reader sees it.
 */
#ifndef bccXML_h
#define bccXML_h

#include "bccImageFileChecks.h"

namespace bcc
{
namespace files
{

constexpr std::size_t MaxAttributeBytes = 1u << 16; // bytes of one attribute value
constexpr std::size_t MaxAttributes = 256;          // attributes of one element

namespace detail
{
struct XMLElement
{
  std::string Name;
  std::map<std::string, std::string> Attributes;
  std::string Text;
  std::vector<std::unique_ptr<XMLElement>> Children;
  std::vector<const XMLElement*> Find(const std::string& name) const
  {
    std::vector<const XMLElement*> out;
    for (const auto& child : this->Children)
    {
      if (child->Name == name)
      {
        out.push_back(child.get());
      }
    }
    return out;
  }
  const XMLElement* First(const std::string& name) const
  {
    const auto all = this->Find(name);
    return all.empty() ? nullptr : all[0];
  }
  const std::string* Attribute(const std::string& name) const
  {
    const auto it = this->Attributes.find(name);
    return it == this->Attributes.end() ? nullptr : &it->second;
  }
};

class XMLParser
{
public:
  explicit XMLParser(const std::string& text)
    : Text(text)
  {
  }

  std::unique_ptr<XMLElement> Parse()
  {
    this->SkipProlog();
    auto root = this->Element(0);
    this->SkipMisc();
    if (this->Position != this->Text.size())
    {
      this->Error("junk after the document element");
    }
    return root;
  }

private:
  [[noreturn]] void Error(const std::string& what)
  {
    Fail("the XML header cannot be parsed (" + what + " at byte " + std::to_string(this->Position) +
      ")");
  }
  bool At(const char* s) const { return this->Text.compare(this->Position, std::strlen(s), s) == 0; }
  void SkipSpace()
  {
    while (this->Position < this->Text.size() &&
      std::isspace(static_cast<unsigned char>(this->Text[this->Position])))
    {
      ++this->Position;
    }
  }
  void SkipPast(const char* end)
  {
    const auto p = this->Text.find(end, this->Position);
    if (p == std::string::npos)
    {
      this->Error(std::string("unclosed construct (no '") + end + "')");
    }
    this->Position = p + std::strlen(end);
  }
  void SkipMisc()
  {
    while (true)
    {
      this->SkipSpace();
      if (this->At("<!--"))
      {
        this->SkipPast("-->");
      }
      else if (this->At("<?"))
      {
        this->SkipPast("?>");
      }
      else
      {
        return;
      }
    }
  }
  void SkipProlog()
  {
    if (this->Text.compare(0, 3, "\xef\xbb\xbf") == 0)
    {
      this->Position = 3;
    }
    this->SkipMisc();
  }
  std::string Name()
  {
    const std::size_t start = this->Position;
    while (this->Position < this->Text.size())
    {
      const char c = this->Text[this->Position];
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' || c == '.')
      {
        ++this->Position;
      }
      else
      {
        break;
      }
    }
    if (start == this->Position)
    {
      this->Error("a name was expected");
    }
    return this->Text.substr(start, this->Position - start);
  }
  std::string Unescape(const std::string& raw)
  {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i)
    {
      if (raw[i] != '&')
      {
        out += raw[i];
        continue;
      }
      const auto semi = raw.find(';', i);
      if (semi == std::string::npos || semi - i > 10)
      {
        this->Error("a malformed entity reference");
      }
      const std::string entity = raw.substr(i + 1, semi - i - 1);
      static const std::map<std::string, char> predefined = { { "lt", '<' }, { "gt", '>' },
        { "amp", '&' }, { "quot", '"' }, { "apos", '\'' } };
      if (predefined.count(entity))
      {
        out += predefined.at(entity);
      }
      else if (entity.size() > 1 && entity[0] == '#')
      {
        char* end = nullptr;
        const long code = entity[1] == 'x' ? std::strtol(entity.c_str() + 2, &end, 16)
                                           : std::strtol(entity.c_str() + 1, &end, 10);
        if (!end || *end != '\0' || code <= 0 || code > 0x7f)
        {
          this->Error("an unsupported character reference");
        }
        out += static_cast<char>(code);
      }
      else
      {
        this->Error("an undefined entity &" + entity + ";");
      }
      i = semi;
    }
    return out;
  }
  std::unique_ptr<XMLElement> Element(int depth)
  {
    if (depth > 64)
    {
      this->Error("elements nested too deeply");
    }
    if (!this->At("<"))
    {
      this->Error("an element was expected");
    }
    ++this->Position;
    auto element = std::unique_ptr<XMLElement>(new XMLElement);
    element->Name = this->Name();
    while (true)
    {
      this->SkipSpace();
      if (this->At("/>"))
      {
        this->Position += 2;
        return element;
      }
      if (this->At(">"))
      {
        ++this->Position;
        break;
      }
      const std::string name = this->Name();
      this->SkipSpace();
      if (!this->At("="))
      {
        this->Error("'=' was expected after attribute " + name);
      }
      ++this->Position;
      this->SkipSpace();
      if (this->Position >= this->Text.size() ||
        (this->Text[this->Position] != '"' && this->Text[this->Position] != '\''))
      {
        this->Error("a quoted attribute value was expected");
      }
      const char quote = this->Text[this->Position++];
      const auto end = this->Text.find(quote, this->Position);
      if (end == std::string::npos)
      {
        this->Error("an unclosed attribute value");
      }
      // VTK's writers write short attributes; a huge one (or very many) is refused here,
      // because the stock XML reader's cost grows with their square.
      if (end - this->Position > MaxAttributeBytes)
      {
        this->Error("attribute " + name + " holds " + std::to_string(end - this->Position) +
          " bytes, over the limit of " + std::to_string(MaxAttributeBytes));
      }
      if (element->Attributes.size() >= MaxAttributes)
      {
        this->Error("element <" + element->Name + "> has more than " +
          std::to_string(MaxAttributes) + " attributes");
      }
      const std::string value = this->Unescape(this->Text.substr(this->Position, end - this->Position));
      if (value.find('<') != std::string::npos && this->Text.compare(this->Position, end - this->Position, value) == 0)
      {
        this->Error("'<' in an attribute value");
      }
      this->Position = end + 1;
      if (element->Attributes.count(name))
      {
        this->Error("attribute " + name + " given twice");
      }
      element->Attributes[name] = value;
    }
    // Content: text, comments, children, then the end tag.
    while (true)
    {
      const auto lt = this->Text.find('<', this->Position);
      if (lt == std::string::npos)
      {
        this->Error("element " + element->Name + " is not closed");
      }
      element->Text += this->Unescape(this->Text.substr(this->Position, lt - this->Position));
      this->Position = lt;
      if (this->At("</"))
      {
        this->Position += 2;
        if (this->Name() != element->Name)
        {
          this->Error("mismatched end tag of " + element->Name);
        }
        this->SkipSpace();
        if (!this->At(">"))
        {
          this->Error("'>' was expected");
        }
        ++this->Position;
        return element;
      }
      if (this->At("<!--"))
      {
        this->SkipPast("-->");
      }
      else if (this->At("<![CDATA["))
      {
        this->Position += 9;
        const auto end = this->Text.find("]]>", this->Position);
        if (end == std::string::npos)
        {
          this->Error("an unclosed CDATA section");
        }
        element->Text += this->Text.substr(this->Position, end - this->Position);
        this->Position = end + 3;
      }
      else if (this->At("<?"))
      {
        this->SkipPast("?>");
      }
      else
      {
        element->Children.push_back(this->Element(depth + 1));
      }
    }
  }

  const std::string& Text;
  std::size_t Position = 0;
};
} // namespace detail

}
}

#endif
